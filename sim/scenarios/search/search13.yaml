# kbsearch scenario generate --objects 6 --seed 213 --aoi 14,10 --name search13
name: search13
seed: 2132577802
aoi: [14.0, 10.0]
robot: [0.836, 8.359, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [7.028, 2.368, 0.237]
- shape: LongCrate
  pose: [4.264, 0.586, 1.554]
- shape: TwinBlueFront
  pose: [10.41, 4.765, 4.8]
- shape: RedPost
  pose: [10.763, 7.562, 0.271]
- shape: RedPost
  pose: [3.904, 5.415, 1.534]
- shape: RedPost
  pose: [13.227, 7.408, 4.947]
obstacles:
- size: [1.32, 0.6, 1.0]
  pose: [2.83, 3.474, 0.0]
- size: [1.68, 0.6, 1.0]
  pose: [5.564, 3.474, 0.0]
- size: [1.52, 0.6, 1.0]
  pose: [8.191, 3.474, 0.0]
- size: [1.36, 0.6, 1.0]
  pose: [9.641, 3.474, 0.0]
- size: [2.12, 0.6, 1.0]
  pose: [11.391, 3.474, 0.0]
- size: [2.19, 0.6, 1.0]
  pose: [2.922, 6.774, 0.0]
- size: [2.17, 0.6, 1.0]
  pose: [6.212, 6.774, 0.0]
- size: [2.29, 0.6, 1.0]
  pose: [9.839, 6.774, 0.0]
- size: [1.68, 0.6, 1.0]
  pose: [11.834, 6.774, 0.0]

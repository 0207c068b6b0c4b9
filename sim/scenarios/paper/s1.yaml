# kbsearch scenario generate --objects 2 --seed 101
name: s1
seed: 666291129
aoi: [9.0, 7.0]
robot: [0.68, 5.209, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [6.842, 2.69, 4.723]
- shape: TwinOrange
  pose: [4.189, 0.972, 1.408]
obstacles:
- size: [2.31, 0.6, 1.0]
  pose: [2.79, 1.805, 0.0]
- size: [1.64, 0.6, 1.0]
  pose: [4.775, 1.805, 0.0]
- size: [1.47, 0.6, 1.0]
  pose: [6.34, 1.805, 0.0]
- size: [1.11, 0.6, 1.0]
  pose: [7.64, 1.805, 0.0]
- size: [1.67, 0.6, 1.0]
  pose: [2.694, 3.737, 0.0]
- size: [1.62, 0.6, 1.0]
  pose: [5.63, 3.737, 0.0]
- size: [2.18, 0.6, 1.0]
  pose: [3.163, 5.1, 0.0]
- size: [1.76, 0.6, 1.0]
  pose: [5.143, 5.1, 0.0]
- size: [2.17, 0.6, 1.0]
  pose: [7.118, 5.1, 0.0]

# kbsearch scenario generate --objects 3 --seed 102
name: s2
seed: 951503466
aoi: [9.0, 7.0]
robot: [0.793, 5.443, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [5.423, 0.735, 1.615]
- shape: TwinOrange
  pose: [1.438, 1.105, 3.156]
- shape: LongCrate
  pose: [4.451, 3.738, 5.0]
obstacles:
- size: [1.76, 0.6, 1.0]
  pose: [2.828, 2.212, 0.0]
- size: [1.88, 0.6, 1.0]
  pose: [4.658, 2.212, 0.0]
- size: [1.49, 0.6, 1.0]
  pose: [6.353, 2.212, 0.0]
- size: [2.31, 0.6, 1.0]
  pose: [2.987, 4.834, 0.0]
- size: [2.31, 0.6, 1.0]
  pose: [5.307, 4.834, 0.0]

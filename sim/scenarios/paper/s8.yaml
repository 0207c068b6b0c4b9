# kbsearch scenario generate --objects 8 --seed 108
name: s8
seed: 1691943403
aoi: [9.0, 7.0]
robot: [0.718, 3.96, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [0.42, 0.735, 1.313]
- shape: TwinBlueFront
  pose: [7.691, 6.086, 0.095]
- shape: GreenCube
  pose: [6.203, 0.53, -0.012]
- shape: TwinOrange
  pose: [3.061, 6.198, 3.214]
- shape: GreenCube
  pose: [1.094, 5.869, 2.979]
- shape: TwinBlueFront
  pose: [1.206, 2.304, 3.211]
- shape: GreenCube
  pose: [6.224, 4.621, 3.236]
- shape: LongCrate
  pose: [7.177, 3.099, 4.567]
obstacles:
- size: [2.04, 0.6, 1.0]
  pose: [3.054, 1.928, 0.0]
- size: [2.05, 0.6, 1.0]
  pose: [6.438, 1.928, 0.0]
- size: [1.43, 0.6, 1.0]
  pose: [2.588, 3.235, 0.0]
- size: [1.57, 0.6, 1.0]
  pose: [4.098, 3.235, 0.0]
- size: [1.64, 0.6, 1.0]
  pose: [5.713, 3.235, 0.0]
- size: [1.69, 0.6, 1.0]
  pose: [2.753, 5.399, 0.0]
- size: [1.23, 0.6, 1.0]
  pose: [4.223, 5.399, 0.0]
- size: [2.13, 0.6, 1.0]
  pose: [5.913, 5.399, 0.0]

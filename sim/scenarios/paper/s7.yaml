# kbsearch scenario generate --objects 7 --seed 107
name: s7
seed: 226343263
aoi: [9.0, 7.0]
robot: [0.739, 3.516, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [7.549, 4.355, 3.083]
- shape: LongCrate
  pose: [1.592, 6.245, 2.903]
- shape: GreenCube
  pose: [2.116, 4.443, 4.745]
- shape: RedPost
  pose: [0.467, 1.045, 3.233]
- shape: TallPillar
  pose: [8.022, 6.199, 0.206]
- shape: TwinOrange
  pose: [0.581, 6.413, 2.851]
- shape: StepL
  pose: [4.48, 6.369, 4.645]
obstacles:
- size: [1.29, 0.6, 1.0]
  pose: [2.438, 1.891, 0.0]
- size: [1.4, 0.6, 1.0]
  pose: [5.277, 1.891, 0.0]
- size: [1.48, 0.6, 1.0]
  pose: [6.727, 1.891, 0.0]
- size: [2.37, 0.6, 1.0]
  pose: [3.156, 3.264, 0.0]
- size: [1.32, 0.6, 1.0]
  pose: [6.09, 3.264, 0.0]
- size: [1.44, 0.6, 1.0]
  pose: [7.48, 3.264, 0.0]
- size: [2.07, 0.6, 1.0]
  pose: [2.628, 5.265, 0.0]
- size: [2.26, 0.6, 1.0]
  pose: [4.803, 5.265, 0.0]
- size: [1.19, 0.6, 1.0]
  pose: [7.603, 5.265, 0.0]

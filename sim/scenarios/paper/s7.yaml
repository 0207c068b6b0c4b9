# kbsearch scenario generate --objects 7 --seed 107
name: s7
seed: 2124536823
aoi: [9.0, 7.0]
robot: [0.882, 2.287, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [6.37, 4.163, -0.236]
- shape: TwinBlueFront
  pose: [7.284, 3.146, 1.834]
- shape: TwinOrange
  pose: [3.939, 0.657, 1.298]
- shape: TwinBlueFront
  pose: [8.283, 1.988, -0.172]
- shape: TallPillar
  pose: [4.182, 5.919, -0.03]
- shape: TallPillar
  pose: [7.488, 0.851, -0.248]
- shape: TwinBlueFront
  pose: [2.961, 0.96, 4.72]
obstacles:
- size: [1.35, 0.6, 1.0]
  pose: [2.232, 2.434, 0.0]
- size: [2.02, 0.6, 1.0]
  pose: [5.39, 2.434, 0.0]
- size: [1.93, 0.6, 1.0]
  pose: [2.383, 4.888, 0.0]
- size: [2.19, 0.6, 1.0]
  pose: [4.453, 4.888, 0.0]
- size: [1.19, 0.6, 1.0]
  pose: [7.606, 4.888, 0.0]

# kbsearch scenario generate --objects 8 --seed 108
name: s8
seed: 9693055
aoi: [9.0, 7.0]
robot: [0.816, 1.207, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [3.34, 1.094, 4.786]
- shape: RedPost
  pose: [0.942, 3.752, 1.538]
- shape: RedPost
  pose: [1.389, 6.151, 4.669]
- shape: LongCrate
  pose: [1.193, 5.513, -0.127]
- shape: RedPost
  pose: [1.113, 2.696, 2.913]
- shape: RedPost
  pose: [2.923, 2.544, 3.0]
- shape: TwinOrange
  pose: [2.911, 6.16, 4.756]
- shape: TwinOrange
  pose: [5.921, 4.224, 0.262]
obstacles:
- size: [1.29, 0.6, 1.0]
  pose: [2.237, 1.66, 0.0]
- size: [1.73, 0.6, 1.0]
  pose: [5.183, 1.66, 0.0]
- size: [1.84, 0.6, 1.0]
  pose: [6.978, 1.66, 0.0]
- size: [1.42, 0.6, 1.0]
  pose: [2.909, 3.273, 0.0]
- size: [2.05, 0.6, 1.0]
  pose: [5.678, 3.273, 0.0]
- size: [1.29, 0.6, 1.0]
  pose: [7.358, 3.273, 0.0]
- size: [1.64, 0.6, 1.0]
  pose: [2.942, 5.012, 0.0]
- size: [1.97, 0.6, 1.0]
  pose: [4.757, 5.012, 0.0]
- size: [1.84, 0.6, 1.0]
  pose: [6.672, 5.012, 0.0]

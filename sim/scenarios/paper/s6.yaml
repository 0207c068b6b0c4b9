# kbsearch scenario generate --objects 6 --seed 106
name: s6
seed: 1177941531
aoi: [9.0, 7.0]
robot: [0.52, 1.237, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [7.504, 1.046, 4.834]
- shape: TwinOrange
  pose: [8.524, 1.125, -0.077]
- shape: TwinOrange
  pose: [5.068, 2.894, 4.814]
- shape: RedPost
  pose: [6.521, 3.024, 4.577]
- shape: TwinOrange
  pose: [6.828, 6.391, 1.585]
- shape: RedPost
  pose: [5.425, 6.473, 4.554]
obstacles:
- size: [1.37, 0.6, 1.0]
  pose: [2.857, 1.729, 0.0]
- size: [1.59, 0.6, 1.0]
  pose: [5.352, 1.729, 0.0]
- size: [1.55, 0.6, 1.0]
  pose: [2.296, 3.785, 0.0]
- size: [1.68, 0.6, 1.0]
  pose: [5.239, 3.785, 0.0]
- size: [0.81, 0.6, 1.0]
  pose: [7.799, 3.785, 0.0]
- size: [1.21, 0.6, 1.0]
  pose: [2.071, 5.006, 0.0]
- size: [1.71, 0.6, 1.0]
  pose: [3.541, 5.006, 0.0]
- size: [1.37, 0.6, 1.0]
  pose: [5.091, 5.006, 0.0]
- size: [0.94, 0.6, 1.0]
  pose: [7.734, 5.006, 0.0]

# kbsearch scenario generate --objects 2 --seed 101
name: s1
seed: 1438100214
aoi: [9.0, 7.0]
robot: [0.678, 1.531, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [6.397, 5.573, 2.99]
- shape: RedPost
  pose: [7.897, 0.974, 4.435]
obstacles:
- size: [1.77, 0.6, 1.0]
  pose: [2.994, 2.442, 0.0]
- size: [1.49, 0.6, 1.0]
  pose: [4.634, 2.442, 0.0]
- size: [1.35, 0.6, 1.0]
  pose: [7.527, 2.442, 0.0]
- size: [1.65, 0.6, 1.0]
  pose: [2.248, 4.579, 0.0]
- size: [1.81, 0.6, 1.0]
  pose: [3.988, 4.579, 0.0]
- size: [1.39, 0.6, 1.0]
  pose: [5.598, 4.579, 0.0]
- size: [1.9, 0.6, 1.0]
  pose: [7.253, 4.579, 0.0]

# kbsearch scenario generate --objects 5 --seed 105
name: s5
seed: 597953927
aoi: [9.0, 7.0]
robot: [0.996, 1.08, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [4.557, 4.376, 4.615]
- shape: TwinBlueFront
  pose: [7.404, 2.381, 2.935]
- shape: RedPost
  pose: [6.967, 0.597, 3.374]
- shape: TwinBlueFront
  pose: [7.941, 4.188, 3.337]
- shape: TwinBlueFront
  pose: [4.826, 0.602, 3.0]
obstacles:
- size: [1.45, 0.6, 1.0]
  pose: [2.442, 1.754, 0.0]
- size: [1.85, 0.6, 1.0]
  pose: [4.102, 1.754, 0.0]
- size: [1.54, 0.6, 1.0]
  pose: [5.807, 1.754, 0.0]
- size: [1.59, 0.6, 1.0]
  pose: [2.407, 3.319, 0.0]
- size: [1.79, 0.6, 1.0]
  pose: [5.27, 3.319, 0.0]
- size: [2.02, 0.6, 1.0]
  pose: [7.185, 3.319, 0.0]
- size: [1.66, 0.6, 1.0]
  pose: [2.872, 5.313, 0.0]
- size: [2.07, 0.6, 1.0]
  pose: [5.768, 5.313, 0.0]

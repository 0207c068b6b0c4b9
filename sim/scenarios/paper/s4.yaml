# kbsearch scenario generate --objects 4 --seed 104
name: s4
seed: 1510822926
aoi: [9.0, 7.0]
robot: [0.846, 1.797, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [3.289, 2.73, 4.778]
- shape: TwinBlueFront
  pose: [6.651, 6.489, 1.513]
- shape: RedPost
  pose: [7.299, 4.423, 3.256]
- shape: RedPost
  pose: [8.489, 2.134, -0.06]
obstacles:
- size: [2.1, 0.6, 1.0]
  pose: [2.75, 1.525, 0.0]
- size: [1.7, 0.6, 1.0]
  pose: [4.66, 1.525, 0.0]
- size: [2.19, 0.6, 1.0]
  pose: [6.615, 1.525, 0.0]
- size: [1.46, 0.6, 1.0]
  pose: [2.79, 3.654, 0.0]
- size: [1.52, 0.6, 1.0]
  pose: [5.4, 3.654, 0.0]
- size: [1.87, 0.6, 1.0]
  pose: [7.105, 3.654, 0.0]
- size: [2.37, 0.6, 1.0]
  pose: [2.633, 5.369, 0.0]
- size: [1.75, 0.6, 1.0]
  pose: [5.708, 5.369, 0.0]
- size: [1.61, 0.6, 1.0]
  pose: [7.398, 5.369, 0.0]

# kbsearch scenario generate --objects 6 --seed 106
name: s6
seed: 559373967
aoi: [9.0, 7.0]
robot: [0.663, 1.61, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [8.076, 5.023, 3.273]
- shape: TwinOrange
  pose: [7.699, 3.385, 0.249]
- shape: TallPillar
  pose: [6.156, 4.278, -0.203]
- shape: RedPost
  pose: [7.178, 6.556, 0.289]
- shape: GreenCube
  pose: [2.462, 0.829, 4.509]
- shape: TwinOrange
  pose: [1.017, 3.045, 3.374]
obstacles:
- size: [1.93, 0.6, 1.0]
  pose: [2.539, 1.849, 0.0]
- size: [1.67, 0.6, 1.0]
  pose: [4.349, 1.849, 0.0]
- size: [1.41, 0.6, 1.0]
  pose: [7.205, 1.849, 0.0]
- size: [1.89, 0.6, 1.0]
  pose: [2.716, 3.248, 0.0]
- size: [1.4, 0.6, 1.0]
  pose: [5.34, 3.248, 0.0]
- size: [2.01, 0.6, 1.0]
  pose: [3.032, 5.485, 0.0]
- size: [2.37, 0.6, 1.0]
  pose: [5.232, 5.485, 0.0]

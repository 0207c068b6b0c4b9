# kbsearch scenario generate --objects 3 --seed 201 --name search01
name: search01
seed: 643310435
aoi: [9.0, 7.0]
robot: [0.768, 3.43, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [2.3, 3.945, 3.062]
- shape: TwinBlueFront
  pose: [0.736, 6.335, 3.393]
- shape: GreenCube
  pose: [4.742, 6.428, 4.434]
obstacles:
- size: [1.82, 0.6, 1.0]
  pose: [2.857, 1.805, 0.0]
- size: [2.27, 0.6, 1.0]
  pose: [6.128, 1.805, 0.0]
- size: [0.93, 0.6, 1.0]
  pose: [7.738, 1.805, 0.0]
- size: [1.5, 0.6, 1.0]
  pose: [2.777, 3.202, 0.0]
- size: [1.48, 0.6, 1.0]
  pose: [5.294, 3.202, 0.0]
- size: [1.59, 0.6, 1.0]
  pose: [2.6, 5.063, 0.0]
- size: [2.13, 0.6, 1.0]
  pose: [5.914, 5.063, 0.0]

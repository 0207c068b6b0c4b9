# kbsearch scenario generate --objects 2 --seed 101
name: s1
seed: 2032485365
aoi: [9.0, 7.0]
robot: [0.614, 5.722, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [7.796, 2.724, 1.7]
- shape: StepL
  pose: [7.193, 4.012, 3.019]
obstacles:
- size: [1.85, 0.6, 1.0]
  pose: [2.733, 1.736, 0.0]
- size: [1.93, 0.6, 1.0]
  pose: [6.051, 1.736, 0.0]
- size: [2.0, 0.6, 1.0]
  pose: [2.705, 3.268, 0.0]
- size: [1.95, 0.6, 1.0]
  pose: [5.619, 3.268, 0.0]
- size: [1.93, 0.6, 1.0]
  pose: [3.159, 5.06, 0.0]
- size: [1.66, 0.6, 1.0]
  pose: [6.323, 5.06, 0.0]

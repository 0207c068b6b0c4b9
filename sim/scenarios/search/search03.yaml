# kbsearch scenario generate --objects 5 --seed 203 --layout dead-ends --name search03
name: search03
seed: 682647013
aoi: [9.0, 7.0]
robot: [0.672, 1.025, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [6.499, 1.593, 4.843]
- shape: StepL
  pose: [8.456, 0.46, 1.568]
- shape: GreenCube
  pose: [6.977, 6.138, 4.754]
- shape: TwinBlueFront
  pose: [0.826, 4.794, 4.779]
- shape: TwinBlueFront
  pose: [7.727, 6.03, 0.16]
obstacles:
- size: [3.97, 0.6, 1.0]
  pose: [3.707, 3.123, 0.0]
- size: [1.36, 0.6, 1.0]
  pose: [7.52, 3.123, 0.0]
- size: [0.3, 1.46, 1.0]
  pose: [2.751, 2.084, 0.0]
- size: [0.3, 3.56, 1.0]
  pose: [2.751, 5.212, 0.0]
- size: [0.3, 1.47, 1.0]
  pose: [5.071, 2.076, 0.0]
- size: [0.3, 3.56, 1.0]
  pose: [5.071, 5.212, 0.0]

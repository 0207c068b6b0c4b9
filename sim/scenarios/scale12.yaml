# kbsearch scenario generate --objects 12 --seed 12
name: scale12
seed: 1315760028
aoi: [9.0, 7.0]
robot: [0.973, 1.636, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [5.825, 5.229, 2.922]
- shape: TwinBlueFront
  pose: [6.662, 0.525, 0.267]
- shape: TwinOrange
  pose: [4.978, 6.018, 3.011]
- shape: TwinOrange
  pose: [2.222, 6.271, 4.698]
- shape: TwinOrange
  pose: [1.07, 5.969, 3.111]
- shape: GreenCube
  pose: [8.29, 1.892, 4.829]
- shape: TwinOrange
  pose: [1.035, 4.662, 3.257]
- shape: TwinBlueFront
  pose: [4.182, 5.326, 3.357]
- shape: TwinOrange
  pose: [1.951, 0.444, 1.314]
- shape: StepL
  pose: [6.559, 6.001, 0.133]
- shape: RedPost
  pose: [3.721, 0.441, 4.703]
- shape: TwinBlueFront
  pose: [7.401, 3.526, 4.459]
obstacles:
- size: [1.48, 0.6, 1.0]
  pose: [2.42, 2.141, 0.0]
- size: [1.34, 0.6, 1.0]
  pose: [3.84, 2.141, 0.0]
- size: [2.23, 0.6, 1.0]
  pose: [5.635, 2.141, 0.0]
- size: [1.7, 0.6, 1.0]
  pose: [2.456, 4.431, 0.0]
- size: [2.31, 0.6, 1.0]
  pose: [5.642, 4.431, 0.0]

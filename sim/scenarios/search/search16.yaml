# kbsearch scenario generate --objects 10 --seed 216 --aoi 14,10 --name search16
name: search16
seed: 789426535
aoi: [14.0, 10.0]
robot: [0.529, 6.121, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [8.084, 9.517, 4.514]
- shape: TwinOrange
  pose: [4.834, 6.317, 4.611]
- shape: TwinBlueFront
  pose: [8.708, 6.172, 1.523]
- shape: TwinBlueFront
  pose: [10.155, 6.585, 2.972]
- shape: TwinOrange
  pose: [1.125, 9.338, 4.512]
- shape: RedPost
  pose: [2.208, 5.609, 4.456]
- shape: TwinOrange
  pose: [2.901, 8.488, -0.241]
- shape: RedPost
  pose: [10.648, 0.952, 1.705]
- shape: LongCrate
  pose: [7.995, 8.49, 3.081]
- shape: StepL
  pose: [0.477, 2.495, 1.462]
obstacles:
- size: [1.67, 0.6, 1.0]
  pose: [2.311, 2.554, 0.0]
- size: [2.11, 0.6, 1.0]
  pose: [4.211, 2.554, 0.0]
- size: [1.99, 0.6, 1.0]
  pose: [6.271, 2.554, 0.0]
- size: [1.59, 0.6, 1.0]
  pose: [9.461, 2.554, 0.0]
- size: [1.88, 0.6, 1.0]
  pose: [12.106, 2.554, 0.0]
- size: [1.59, 0.6, 1.0]
  pose: [2.771, 4.784, 0.0]
- size: [2.33, 0.6, 1.0]
  pose: [5.938, 4.784, 0.0]
- size: [1.34, 0.6, 1.0]
  pose: [8.696, 4.784, 0.0]
- size: [2.04, 0.6, 1.0]
  pose: [11.715, 4.784, 0.0]
- size: [1.41, 0.6, 1.0]
  pose: [2.659, 7.374, 0.0]
- size: [1.32, 0.6, 1.0]
  pose: [4.034, 7.374, 0.0]
- size: [2.22, 0.6, 1.0]
  pose: [6.926, 7.374, 0.0]
- size: [1.81, 0.6, 1.0]
  pose: [10.404, 7.374, 0.0]
- size: [1.88, 0.6, 1.0]
  pose: [12.259, 7.374, 0.0]

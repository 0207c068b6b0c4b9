# kbsearch scenario generate --objects 6 --seed 209 --aoi 12,8 --layout dead-ends --name search09
name: search09
seed: 1768393876
aoi: [12.0, 8.0]
robot: [0.621, 6.209, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [7.572, 5.82, 3.103]
- shape: TwinOrange
  pose: [6.51, 6.226, 4.807]
- shape: StepL
  pose: [6.581, 0.531, 3.257]
- shape: TwinOrange
  pose: [10.742, 1.432, 1.441]
- shape: TwinOrange
  pose: [2.031, 0.725, 0.107]
- shape: TwinBlueFront
  pose: [5.506, 0.479, 0.148]
obstacles:
- size: [0.81, 0.6, 1.0]
  pose: [2.587, 3.716, 0.0]
- size: [7.09, 0.6, 1.0]
  pose: [7.655, 3.716, 0.0]
- size: [0.3, 2.14, 1.0]
  pose: [2.939, 2.338, 0.0]
- size: [0.3, 2.8, 1.0]
  pose: [2.939, 5.426, 0.0]
- size: [0.3, 2.18, 1.0]
  pose: [5.788, 2.315, 0.0]
- size: [0.3, 2.86, 1.0]
  pose: [5.788, 5.458, 0.0]
- size: [0.3, 2.15, 1.0]
  pose: [8.771, 2.333, 0.0]
- size: [0.3, 2.72, 1.0]
  pose: [8.771, 5.384, 0.0]

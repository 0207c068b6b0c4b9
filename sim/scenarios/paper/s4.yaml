# kbsearch scenario generate --objects 4 --seed 104
name: s4
seed: 429860828
aoi: [9.0, 7.0]
robot: [0.863, 5.918, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [4.073, 0.896, 2.92]
- shape: TwinOrange
  pose: [3.01, 5.837, 1.482]
- shape: StepL
  pose: [7.248, 0.898, 0.292]
- shape: RedPost
  pose: [4.452, 4.46, 4.903]
obstacles:
- size: [2.15, 0.6, 1.0]
  pose: [2.789, 2.19, 0.0]
- size: [2.37, 0.6, 1.0]
  pose: [5.059, 2.19, 0.0]
- size: [1.95, 0.6, 1.0]
  pose: [7.229, 2.19, 0.0]
- size: [1.86, 0.6, 1.0]
  pose: [2.919, 4.585, 0.0]
- size: [1.95, 0.6, 1.0]
  pose: [5.973, 4.585, 0.0]
- size: [1.24, 0.6, 1.0]
  pose: [7.578, 4.585, 0.0]

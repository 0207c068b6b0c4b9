# kbsearch scenario generate --objects 3 --seed 102
name: s2
seed: 2098273078
aoi: [9.0, 7.0]
robot: [0.648, 0.949, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [6.787, 0.885, 1.648]
- shape: StepL
  pose: [0.72, 5.549, 4.953]
- shape: TwinOrange
  pose: [0.925, 4.693, 1.573]
obstacles:
- size: [1.37, 0.6, 1.0]
  pose: [2.296, 2.521, 0.0]
- size: [2.03, 0.6, 1.0]
  pose: [4.006, 2.521, 0.0]
- size: [1.4, 0.6, 1.0]
  pose: [6.656, 2.521, 0.0]
- size: [1.62, 0.6, 1.0]
  pose: [2.941, 4.704, 0.0]
- size: [2.0, 0.6, 1.0]
  pose: [4.761, 4.704, 0.0]
- size: [1.21, 0.6, 1.0]
  pose: [7.598, 4.704, 0.0]

# kbsearch scenario generate --objects 7 --seed 214 --aoi 14,10 --layout corridor --name search14
name: search14
seed: 4121967
aoi: [14.0, 10.0]
robot: [0.711, 0.937, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [2.586, 0.799, 3.372]
- shape: TallPillar
  pose: [4.165, 9.043, 0.238]
- shape: TallPillar
  pose: [0.95, 4.984, 0.099]
- shape: TwinOrange
  pose: [9.415, 1.194, 4.562]
- shape: TwinBlueFront
  pose: [2.539, 7.951, 4.971]
- shape: StepL
  pose: [11.752, 1.362, -0.063]
- shape: TwinBlueFront
  pose: [7.421, 8.572, 3.024]
obstacles:
- size: [0.96, 0.6, 1.0]
  pose: [2.558, 4.862, 0.0]
- size: [8.7, 0.6, 1.0]
  pose: [8.468, 4.862, 0.0]
- size: [2.52, 0.6, 1.0]
  pose: [3.338, 6.75, 0.0]
- size: [3.27, 0.6, 1.0]
  pose: [7.502, 6.75, 0.0]
- size: [2.51, 0.6, 1.0]
  pose: [11.563, 6.75, 0.0]
- size: [1.82, 0.6, 1.0]
  pose: [2.869, 2.281, 0.0]
- size: [3.78, 0.6, 1.0]
  pose: [6.697, 2.281, 0.0]
- size: [3.2, 0.6, 1.0]
  pose: [11.398, 2.281, 0.0]

# kbsearch scenario generate --objects 16 --seed 16
name: scale16
seed: 1173341913
aoi: [9.0, 7.0]
robot: [0.584, 2.355, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [1.99, 4.185, 0.07]
- shape: RedPost
  pose: [7.618, 4.441, 1.56]
- shape: StepL
  pose: [8.328, 0.943, 1.718]
- shape: TwinOrange
  pose: [5.073, 0.473, 3.276]
- shape: GreenCube
  pose: [8.435, 4.784, -0.063]
- shape: TwinOrange
  pose: [0.483, 4.951, 1.568]
- shape: RedPost
  pose: [8.171, 5.499, 1.585]
- shape: LongCrate
  pose: [4.778, 6.221, 4.508]
- shape: TwinBlueFront
  pose: [3.758, 0.731, 1.806]
- shape: GreenCube
  pose: [2.706, 5.816, 3.42]
- shape: RedPost
  pose: [0.452, 6.461, 2.918]
- shape: TwinBlueFront
  pose: [7.504, 0.858, 0.103]
- shape: TwinOrange
  pose: [1.308, 0.677, 4.728]
- shape: TwinOrange
  pose: [4.905, 3.379, -0.227]
- shape: TwinOrange
  pose: [6.505, 3.579, 1.678]
- shape: RedPost
  pose: [2.77, 3.159, 3.109]
obstacles:
- size: [1.53, 0.6, 1.0]
  pose: [2.28, 2.453, 0.0]
- size: [1.63, 0.6, 1.0]
  pose: [3.87, 2.453, 0.0]
- size: [1.75, 0.6, 1.0]
  pose: [6.721, 2.453, 0.0]
- size: [1.43, 0.6, 1.0]
  pose: [2.876, 4.963, 0.0]
- size: [1.56, 0.6, 1.0]
  pose: [5.764, 4.963, 0.0]

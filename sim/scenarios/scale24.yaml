# kbsearch scenario generate --objects 24 --seed 24
name: scale24
seed: 821789028
aoi: [9.0, 7.0]
robot: [0.703, 3.948, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [2.461, 5.668, 4.558]
- shape: StepL
  pose: [5.238, 5.834, -0.094]
- shape: TwinBlueFront
  pose: [6.426, 6.429, 4.786]
- shape: RedPost
  pose: [1.089, 5.902, -0.032]
- shape: GreenCube
  pose: [2.254, 0.954, 4.871]
- shape: TwinBlueFront
  pose: [4.703, 1.291, 0.192]
- shape: TwinBlueFront
  pose: [1.012, 2.123, 4.634]
- shape: GreenCube
  pose: [7.503, 5.241, -0.046]
- shape: StepL
  pose: [4.279, 3.231, 4.426]
- shape: StepL
  pose: [3.14, 1.151, -0.281]
- shape: TwinOrange
  pose: [3.182, 6.143, 0.239]
- shape: TallPillar
  pose: [7.654, 1.335, 3.346]
- shape: RedPost
  pose: [7.533, 6.048, 4.915]
- shape: TwinOrange
  pose: [2.084, 3.52, 4.769]
- shape: RedPost
  pose: [5.673, 1.148, 0.214]
- shape: TwinBlueFront
  pose: [6.498, 1.015, 1.648]
- shape: LongCrate
  pose: [8.247, 3.916, -0.223]
- shape: RedPost
  pose: [4.462, 4.52, -0.216]
- shape: LongCrate
  pose: [3.83, 5.287, -0.089]
- shape: TwinOrange
  pose: [4.463, 6.118, 1.585]
- shape: LongCrate
  pose: [6.455, 5.365, 1.419]
- shape: RedPost
  pose: [0.924, 0.446, 4.875]
- shape: RedPost
  pose: [2.78, 3.604, 1.4]
- shape: TwinOrange
  pose: [5.018, 0.625, 4.891]
obstacles:
- size: [1.88, 0.6, 1.0]
  pose: [2.791, 2.337, 0.0]
- size: [1.3, 0.6, 1.0]
  pose: [4.391, 2.337, 0.0]
- size: [2.18, 0.6, 1.0]
  pose: [6.141, 2.337, 0.0]
- size: [0.96, 0.6, 1.0]
  pose: [7.721, 2.337, 0.0]
- size: [1.92, 0.6, 1.0]
  pose: [3.002, 4.385, 0.0]
- size: [1.65, 0.6, 1.0]
  pose: [5.887, 4.385, 0.0]

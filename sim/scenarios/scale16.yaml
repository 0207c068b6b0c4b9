# kbsearch scenario generate --objects 16 --seed 16
name: scale16
seed: 1156579489
aoi: [9.0, 7.0]
robot: [0.715, 1.064, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [5.722, 0.441, -0.068]
- shape: TallPillar
  pose: [0.976, 6.533, 4.854]
- shape: GreenCube
  pose: [3.292, 4.453, -0.255]
- shape: TwinBlueFront
  pose: [2.872, 6.55, -0.093]
- shape: TwinBlueFront
  pose: [6.274, 4.289, -0.266]
- shape: TwinOrange
  pose: [7.028, 2.383, 3.164]
- shape: LongCrate
  pose: [7.387, 4.538, 3.434]
- shape: TwinOrange
  pose: [6.943, 3.591, 0.148]
- shape: TwinOrange
  pose: [0.877, 4.319, 1.698]
- shape: TwinOrange
  pose: [8.109, 0.553, 1.777]
- shape: TwinOrange
  pose: [8.508, 2.597, 4.984]
- shape: TwinBlueFront
  pose: [4.621, 2.431, 3.44]
- shape: RedPost
  pose: [3.977, 4.439, 0.083]
- shape: GreenCube
  pose: [0.575, 2.687, 1.379]
- shape: TwinBlueFront
  pose: [1.138, 5.822, 1.426]
- shape: TwinBlueFront
  pose: [1.93, 4.418, -0.096]
obstacles:
- size: [1.23, 0.6, 1.0]
  pose: [2.512, 1.659, 0.0]
- size: [2.22, 0.6, 1.0]
  pose: [4.247, 1.659, 0.0]
- size: [1.42, 0.6, 1.0]
  pose: [7.448, 1.659, 0.0]
- size: [2.35, 0.6, 1.0]
  pose: [3.128, 3.293, 0.0]
- size: [2.0, 0.6, 1.0]
  pose: [5.313, 3.293, 0.0]
- size: [1.87, 0.6, 1.0]
  pose: [2.574, 5.523, 0.0]
- size: [1.66, 0.6, 1.0]
  pose: [5.323, 5.523, 0.0]
- size: [1.7, 0.6, 1.0]
  pose: [7.013, 5.523, 0.0]

# kbsearch scenario generate --objects 35 --seed 302 --aoi 20,15 --layout warehouse --target Lantern --shapes ../search/search-shapes.ttl --name warehouse02
name: warehouse02
seed: 1226937361
aoi: [20.0, 15.0]
robot: [0.943, 4.789, 0.0]
target: Lantern
objects:
- shape: Lantern
  pose: [14.47, 9.617, 4.725]
- shape: LanternTwinBack
  pose: [12.925, 14.044, 1.458]
- shape: TwinOrange
  pose: [7.83, 3.874, 3.046]
- shape: LanternTwinLeft
  pose: [3.532, 13.719, 2.853]
- shape: LanternTwinBack
  pose: [0.842, 9.071, 3.313]
- shape: LanternTwinLeft
  pose: [10.545, 3.686, 1.447]
- shape: LanternTwinLeft
  pose: [6.681, 9.589, 4.418]
- shape: TwinOrange
  pose: [18.847, 6.248, 1.618]
- shape: TargetBox
  pose: [0.818, 0.731, 4.677]
- shape: CyanPost
  pose: [16.373, 10.302, 0.051]
- shape: TwinOrange
  pose: [8.63, 3.739, 1.312]
- shape: TwinOrange
  pose: [12.019, 9.785, 2.91]
- shape: LongCrate
  pose: [19.544, 12.176, 4.701]
- shape: LanternTwinBack
  pose: [18.828, 11.013, 4.731]
- shape: LanternTwinBack
  pose: [13.512, 1.113, 0.211]
- shape: RedPost
  pose: [7.83, 10.278, 1.864]
- shape: LongCrate
  pose: [5.647, 10.048, 4.877]
- shape: TwinBlueFront
  pose: [11.043, 13.047, 1.371]
- shape: TwinOrange
  pose: [19.035, 3.795, 3.085]
- shape: CyanPost
  pose: [9.051, 7.575, 0.04]
- shape: LongCrate
  pose: [4.075, 1.024, 0.049]
- shape: CyanPost
  pose: [2.632, 9.416, 0.009]
- shape: TargetBox
  pose: [18.903, 5.207, 1.281]
- shape: LanternTwinBack
  pose: [18.299, 13.682, 2.861]
- shape: LongCrate
  pose: [5.352, 13.118, 4.631]
- shape: LongCrate
  pose: [0.767, 7.705, -0.111]
- shape: StepL
  pose: [6.884, 13.902, 1.374]
- shape: LongCrate
  pose: [10.5, 13.888, 4.56]
- shape: TargetBox
  pose: [15.034, 3.969, 1.311]
- shape: TallPillar
  pose: [9.056, 6.502, 1.856]
- shape: LanternTwinLeft
  pose: [8.148, 0.785, 2.907]
- shape: GreenCube
  pose: [5.745, 1.087, 2.877]
- shape: LanternTwinBack
  pose: [13.358, 4.322, -0.032]
- shape: LanternTwinLeft
  pose: [12.549, 1.237, 0.153]
- shape: StepL
  pose: [7.427, 7.138, 3.208]
obstacles:
- size: [6.07, 1.2, 1.0]
  pose: [5.014, 2.46, 0.0]
- size: [8.54, 1.2, 1.0]
  pose: [14.079, 2.46, 0.0]
- size: [6.07, 1.2, 1.0]
  pose: [5.014, 5.427, 0.0]
- size: [8.54, 1.2, 1.0]
  pose: [14.079, 5.427, 0.0]
- size: [6.07, 1.2, 1.0]
  pose: [5.014, 8.297, 0.0]
- size: [8.54, 1.2, 1.0]
  pose: [14.079, 8.297, 0.0]
- size: [6.07, 1.2, 1.0]
  pose: [5.014, 11.675, 0.0]
- size: [8.54, 1.2, 1.0]
  pose: [14.079, 11.675, 0.0]
shapes: [../search/search-shapes.ttl]

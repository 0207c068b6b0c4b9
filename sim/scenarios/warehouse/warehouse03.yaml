# kbsearch scenario generate --objects 40 --seed 303 --aoi 24,18 --layout warehouse --name warehouse03
name: warehouse03
seed: 692392189
aoi: [24.0, 18.0]
robot: [0.922, 7.871, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [14.109, 15.277, 4.755]
- shape: TwinOrange
  pose: [11.451, 15.858, 4.904]
- shape: TwinBlueFront
  pose: [23.579, 6.488, 4.527]
- shape: TwinOrange
  pose: [8.42, 12.68, 4.921]
- shape: TallPillar
  pose: [23.537, 7.661, 4.819]
- shape: RedPost
  pose: [12.388, 0.585, 4.942]
- shape: RedPost
  pose: [4.969, 16.803, 2.996]
- shape: RedPost
  pose: [0.591, 9.51, 1.487]
- shape: RedPost
  pose: [8.484, 6.489, 0.26]
- shape: TwinOrange
  pose: [5.473, 12.835, 0.263]
- shape: TallPillar
  pose: [19.842, 9.489, -0.18]
- shape: TwinOrange
  pose: [1.981, 9.732, 0.109]
- shape: TallPillar
  pose: [14.576, 3.634, 3.287]
- shape: GreenCube
  pose: [0.962, 1.437, -0.296]
- shape: TwinBlueFront
  pose: [7.734, 2.842, 1.55]
- shape: TwinOrange
  pose: [23.111, 9.551, 4.679]
- shape: StepL
  pose: [14.584, 6.785, 3.249]
- shape: LongCrate
  pose: [11.39, 0.633, 1.546]
- shape: TallPillar
  pose: [9.928, 17.531, 3.06]
- shape: TwinBlueFront
  pose: [6.73, 3.131, 2.929]
- shape: RedPost
  pose: [0.778, 15.14, 2.882]
- shape: TallPillar
  pose: [16.166, 3.066, 2.909]
- shape: GreenCube
  pose: [11.198, 6.708, 4.781]
- shape: StepL
  pose: [1.515, 17.347, 3.181]
- shape: TwinBlueFront
  pose: [5.871, 7.233, 1.83]
- shape: TwinBlueFront
  pose: [15.27, 15.394, 3.059]
- shape: StepL
  pose: [17.863, 17.33, 4.949]
- shape: TwinBlueFront
  pose: [4.012, 3.167, 4.723]
- shape: RedPost
  pose: [6.396, 0.468, -0.213]
- shape: TwinOrange
  pose: [0.576, 17.082, 1.786]
- shape: TallPillar
  pose: [6.077, 6.491, -0.18]
- shape: RedPost
  pose: [8.542, 0.959, 4.582]
- shape: TwinBlueFront
  pose: [4.107, 12.876, -0.087]
- shape: StepL
  pose: [0.604, 5.557, 4.95]
- shape: RedPost
  pose: [13.305, 3.593, 0.168]
- shape: TallPillar
  pose: [3.262, 16.803, 3.341]
- shape: TwinOrange
  pose: [14.561, 1.579, 2.86]
- shape: TwinOrange
  pose: [13.518, 7.204, 4.799]
- shape: RedPost
  pose: [4.284, 6.463, 1.493]
- shape: GreenCube
  pose: [11.033, 3.611, 1.809]
obstacles:
- size: [5.0, 1.2, 1.0]
  pose: [4.613, 2.006, 0.0]
- size: [5.17, 1.2, 1.0]
  pose: [11.096, 2.006, 0.0]
- size: [7.35, 1.2, 1.0]
  pose: [18.997, 2.006, 0.0]
- size: [5.0, 1.2, 1.0]
  pose: [4.613, 5.206, 0.0]
- size: [5.17, 1.2, 1.0]
  pose: [11.096, 5.206, 0.0]
- size: [7.35, 1.2, 1.0]
  pose: [18.997, 5.206, 0.0]
- size: [5.0, 1.2, 1.0]
  pose: [4.613, 8.448, 0.0]
- size: [5.17, 1.2, 1.0]
  pose: [11.096, 8.448, 0.0]
- size: [7.35, 1.2, 1.0]
  pose: [18.997, 8.448, 0.0]
- size: [5.0, 1.2, 1.0]
  pose: [4.613, 11.299, 0.0]
- size: [5.17, 1.2, 1.0]
  pose: [11.096, 11.299, 0.0]
- size: [7.35, 1.2, 1.0]
  pose: [18.997, 11.299, 0.0]
- size: [5.0, 1.2, 1.0]
  pose: [4.613, 14.105, 0.0]
- size: [5.17, 1.2, 1.0]
  pose: [11.096, 14.105, 0.0]
- size: [7.35, 1.2, 1.0]
  pose: [18.997, 14.105, 0.0]

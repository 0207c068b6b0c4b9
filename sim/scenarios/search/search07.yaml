# kbsearch scenario generate --objects 4 --seed 207 --aoi 12,8 --name search07
name: search07
seed: 228877933
aoi: [12.0, 8.0]
robot: [0.747, 6.687, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [7.328, 1.324, 1.706]
- shape: LongCrate
  pose: [10.463, 6.938, 4.822]
- shape: LongCrate
  pose: [4.028, 3.593, -0.248]
- shape: GreenCube
  pose: [6.758, 6.87, 1.737]
obstacles:
- size: [1.78, 0.6, 1.0]
  pose: [2.939, 2.712, 0.0]
- size: [1.54, 0.6, 1.0]
  pose: [4.609, 2.712, 0.0]
- size: [2.4, 0.6, 1.0]
  pose: [6.589, 2.712, 0.0]
- size: [1.92, 0.6, 1.0]
  pose: [10.001, 2.712, 0.0]
- size: [2.07, 0.6, 1.0]
  pose: [2.436, 5.237, 0.0]
- size: [1.6, 0.6, 1.0]
  pose: [5.488, 5.237, 0.0]
- size: [1.78, 0.6, 1.0]
  pose: [8.35, 5.237, 0.0]

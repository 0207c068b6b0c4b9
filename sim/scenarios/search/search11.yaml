# kbsearch scenario generate --objects 8 --seed 211 --aoi 12,8 --layout corridor --name search11
name: search11
seed: 341297381
aoi: [12.0, 8.0]
robot: [0.689, 1.968, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [11.5, 5.976, 5.0]
- shape: TwinOrange
  pose: [4.112, 0.583, 4.662]
- shape: GreenCube
  pose: [2.618, 0.723, 1.69]
- shape: RedPost
  pose: [7.918, 6.256, -0.057]
- shape: TallPillar
  pose: [7.093, 5.896, 1.84]
- shape: RedPost
  pose: [6.704, 2.685, 2.975]
- shape: TallPillar
  pose: [11.586, 1.442, -0.254]
- shape: LongCrate
  pose: [6.114, 4.153, 3.092]
obstacles:
- size: [4.09, 0.6, 1.0]
  pose: [4.244, 3.314, 0.0]
- size: [3.6, 0.6, 1.0]
  pose: [9.035, 3.314, 0.0]
- size: [1.72, 0.6, 1.0]
  pose: [3.055, 5.144, 0.0]
- size: [1.93, 0.6, 1.0]
  pose: [5.989, 5.144, 0.0]
- size: [2.71, 0.6, 1.0]
  pose: [9.48, 5.144, 0.0]
- size: [1.64, 0.6, 1.0]
  pose: [2.659, 1.507, 0.0]
- size: [2.75, 0.6, 1.0]
  pose: [6.137, 1.507, 0.0]
- size: [2.19, 0.6, 1.0]
  pose: [9.904, 1.507, 0.0]

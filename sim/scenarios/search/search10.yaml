# kbsearch scenario generate --objects 7 --seed 210 --aoi 12,8 --shapes search-shapes.ttl --name search10
name: search10
seed: 1339754341
aoi: [12.0, 8.0]
robot: [0.59, 5.756, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [1.887, 3.869, 3.043]
- shape: CyanPost
  pose: [4.809, 6.617, 3.006]
- shape: Lantern
  pose: [10.063, 3.677, 3.261]
- shape: TwinBlueFront
  pose: [4.843, 3.99, 4.967]
- shape: GreenCube
  pose: [5.249, 7.368, 4.601]
- shape: CyanPost
  pose: [8.139, 5.86, 4.989]
- shape: LanternTwinBack
  pose: [9.087, 1.564, 4.469]
obstacles:
- size: [1.83, 0.6, 1.0]
  pose: [2.926, 2.877, 0.0]
- size: [1.73, 0.6, 1.0]
  pose: [4.716, 2.877, 0.0]
- size: [1.93, 0.6, 1.0]
  pose: [6.556, 2.877, 0.0]
- size: [1.8, 0.6, 1.0]
  pose: [9.807, 2.877, 0.0]
- size: [2.24, 0.6, 1.0]
  pose: [3.3, 5.053, 0.0]
- size: [2.23, 0.6, 1.0]
  pose: [6.565, 5.053, 0.0]
- size: [1.48, 0.6, 1.0]
  pose: [9.822, 5.053, 0.0]
shapes: [search-shapes.ttl]

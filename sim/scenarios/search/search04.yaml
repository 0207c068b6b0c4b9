# kbsearch scenario generate --objects 6 --seed 204 --target Lantern --shapes search-shapes.ttl --name search04
name: search04
seed: 2108389316
aoi: [9.0, 7.0]
robot: [0.638, 6.219, 0.0]
target: Lantern
objects:
- shape: Lantern
  pose: [4.717, 0.563, 4.814]
- shape: RedPost
  pose: [5.957, 3.14, 1.853]
- shape: TargetBox
  pose: [2.514, 0.423, 3.208]
- shape: TwinOrange
  pose: [3.185, 5.945, 1.447]
- shape: BoxTwinLeft
  pose: [3.169, 2.848, 3.292]
- shape: TallPillar
  pose: [5.534, 0.938, -0.102]
obstacles:
- size: [2.2, 0.6, 1.0]
  pose: [2.798, 2.083, 0.0]
- size: [1.9, 0.6, 1.0]
  pose: [4.858, 2.083, 0.0]
- size: [1.19, 0.6, 1.0]
  pose: [7.609, 2.083, 0.0]
- size: [2.21, 0.6, 1.0]
  pose: [3.103, 4.677, 0.0]
- size: [1.68, 0.6, 1.0]
  pose: [6.451, 4.677, 0.0]
shapes: [search-shapes.ttl]

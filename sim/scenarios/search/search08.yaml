# kbsearch scenario generate --objects 5 --seed 208 --aoi 12,8 --layout corridor --target Lantern --shapes search-shapes.ttl --name search08
name: search08
seed: 1668119490
aoi: [12.0, 8.0]
robot: [0.845, 5.094, 0.0]
target: Lantern
objects:
- shape: Lantern
  pose: [8.857, 1.386, 1.285]
- shape: GreenCube
  pose: [0.708, 2.425, 4.55]
- shape: BoxTwinBack
  pose: [8.289, 0.514, 1.275]
- shape: TwinOrange
  pose: [11.441, 3.103, 1.728]
- shape: TwinBlueFront
  pose: [3.387, 7.148, 3.204]
obstacles:
- size: [5.01, 0.6, 1.0]
  pose: [4.152, 2.413, 0.0]
- size: [1.17, 0.6, 1.0]
  pose: [8.152, 2.413, 0.0]
- size: [1.08, 0.6, 1.0]
  pose: [10.491, 2.413, 0.0]
- size: [3.73, 0.6, 1.0]
  pose: [3.513, 4.379, 0.0]
- size: [1.77, 0.6, 1.0]
  pose: [7.425, 4.379, 0.0]
- size: [1.63, 0.6, 1.0]
  pose: [10.217, 4.379, 0.0]
- size: [2.12, 0.6, 1.0]
  pose: [3.151, 6.34, 0.0]
- size: [2.98, 0.6, 1.0]
  pose: [6.705, 6.34, 0.0]
- size: [1.68, 0.6, 1.0]
  pose: [10.158, 6.34, 0.0]
shapes: [search-shapes.ttl]

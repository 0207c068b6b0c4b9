# kbsearch scenario generate --objects 9 --seed 212 --aoi 12,8 --layout dead-ends --shapes search-shapes.ttl --name search12
name: search12
seed: 2065741428
aoi: [12.0, 8.0]
robot: [0.848, 4.676, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [1.778, 1.672, 3.265]
- shape: LongCrate
  pose: [6.79, 0.807, 1.841]
- shape: Lantern
  pose: [1.006, 0.992, 1.275]
- shape: TwinBlueFront
  pose: [9.916, 4.369, 2.934]
- shape: TwinBlueFront
  pose: [5.004, 6.383, 2.849]
- shape: BoxTwinBack
  pose: [5.108, 2.606, 3.194]
- shape: BoxTwinLeft
  pose: [10.089, 5.985, 4.783]
- shape: TwinOrange
  pose: [11.581, 1.847, 0.045]
- shape: RedPost
  pose: [8.228, 0.799, 1.411]
obstacles:
- size: [1.89, 0.6, 1.0]
  pose: [2.803, 3.571, 0.0]
- size: [6.36, 0.6, 1.0]
  pose: [8.019, 3.571, 0.0]
- size: [0.3, 2.02, 1.0]
  pose: [3.113, 2.252, 0.0]
- size: [0.3, 3.11, 1.0]
  pose: [3.113, 5.434, 0.0]
- size: [0.3, 2.01, 1.0]
  pose: [5.877, 2.257, 0.0]
- size: [0.3, 2.83, 1.0]
  pose: [5.877, 5.297, 0.0]
- size: [0.3, 2.18, 1.0]
  pose: [8.939, 2.17, 0.0]
- size: [0.3, 4.11, 1.0]
  pose: [8.939, 5.935, 0.0]
shapes: [search-shapes.ttl]

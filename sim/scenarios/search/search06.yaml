# kbsearch scenario generate --objects 8 --seed 206 --layout dead-ends --target Lantern --shapes search-shapes.ttl --name search06
name: search06
seed: 1993012623
aoi: [9.0, 7.0]
robot: [0.698, 1.595, 0.0]
target: Lantern
objects:
- shape: Lantern
  pose: [3.29, 0.878, 4.821]
- shape: GreenCube
  pose: [0.924, 3.964, 3.317]
- shape: CyanPost
  pose: [7.889, 4.728, 3.199]
- shape: LanternTwinBack
  pose: [4.463, 1.904, 5.006]
- shape: TwinBlueFront
  pose: [6.745, 0.457, 4.842]
- shape: CyanPost
  pose: [7.142, 1.557, 1.485]
- shape: TwinBlueFront
  pose: [3.65, 5.298, 0.176]
- shape: LongCrate
  pose: [6.473, 6.201, 1.568]
obstacles:
- size: [1.06, 0.6, 1.0]
  pose: [2.294, 3.555, 0.0]
- size: [4.3, 0.6, 1.0]
  pose: [6.05, 3.555, 0.0]
- size: [0.3, 2.17, 1.0]
  pose: [2.581, 2.162, 0.0]
- size: [0.3, 3.13, 1.0]
  pose: [2.581, 5.427, 0.0]
- size: [0.3, 1.86, 1.0]
  pose: [5.598, 2.313, 0.0]
- size: [0.3, 1.91, 1.0]
  pose: [5.598, 4.821, 0.0]
shapes: [search-shapes.ttl]

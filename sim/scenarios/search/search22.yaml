# kbsearch scenario generate --objects 12 --seed 222 --aoi 18,12 --target Lantern --shapes search-shapes.ttl --name search22
name: search22
seed: 1446475124
aoi: [18.0, 12.0]
robot: [0.967, 5.455, 0.0]
target: Lantern
objects:
- shape: Lantern
  pose: [5.477, 10.106, 4.619]
- shape: RedPost
  pose: [7.565, 2.843, 3.431]
- shape: LongCrate
  pose: [7.963, 11.394, 4.881]
- shape: LanternTwinBack
  pose: [15.366, 8.75, 4.444]
- shape: LanternTwinBack
  pose: [9.257, 9.539, 4.564]
- shape: StepL
  pose: [1.007, 8.269, -0.261]
- shape: RedPost
  pose: [4.176, 5.479, 4.953]
- shape: TwinBlueFront
  pose: [6.456, 10.754, 4.994]
- shape: TallPillar
  pose: [0.708, 7.518, 0.038]
- shape: LanternTwinBack
  pose: [11.743, 11.175, 1.469]
- shape: LanternTwinLeft
  pose: [0.443, 9.833, -0.189]
- shape: CyanPost
  pose: [17.3, 1.15, -0.277]
obstacles:
- size: [1.48, 0.6, 1.0]
  pose: [2.446, 4.011, 0.0]
- size: [1.67, 0.6, 1.0]
  pose: [4.031, 4.011, 0.0]
- size: [1.71, 0.6, 1.0]
  pose: [5.731, 4.011, 0.0]
- size: [1.72, 0.6, 1.0]
  pose: [8.831, 4.011, 0.0]
- size: [1.52, 0.6, 1.0]
  pose: [10.461, 4.011, 0.0]
- size: [1.21, 0.6, 1.0]
  pose: [13.002, 4.011, 0.0]
- size: [1.37, 0.6, 1.0]
  pose: [14.302, 4.011, 0.0]
- size: [1.57, 0.6, 1.0]
  pose: [15.782, 4.011, 0.0]
- size: [1.58, 0.6, 1.0]
  pose: [2.644, 7.744, 0.0]
- size: [2.1, 0.6, 1.0]
  pose: [4.494, 7.744, 0.0]
- size: [1.38, 0.6, 1.0]
  pose: [6.244, 7.744, 0.0]
- size: [1.86, 0.6, 1.0]
  pose: [7.874, 7.744, 0.0]
- size: [1.47, 0.6, 1.0]
  pose: [9.549, 7.744, 0.0]
- size: [1.63, 0.6, 1.0]
  pose: [11.109, 7.744, 0.0]
- size: [1.43, 0.6, 1.0]
  pose: [12.649, 7.744, 0.0]
- size: [2.39, 0.6, 1.0]
  pose: [14.569, 7.744, 0.0]
shapes: [search-shapes.ttl]

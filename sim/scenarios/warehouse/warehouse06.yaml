# kbsearch scenario generate --objects 50 --seed 306 --aoi 30,20 --layout warehouse --target Lantern --shapes ../search/search-shapes.ttl --name warehouse06
name: warehouse06
seed: 1643396802
aoi: [30.0, 20.0]
robot: [0.614, 11.939, 0.0]
target: Lantern
objects:
- shape: Lantern
  pose: [20.08, 2.522, 1.749]
- shape: LanternTwinBack
  pose: [3.146, 10.161, 3.114]
- shape: GreenCube
  pose: [16.691, 0.772, 2.983]
- shape: StepL
  pose: [17.918, 10.785, -0.261]
- shape: GreenCube
  pose: [14.102, 16.282, 3.009]
- shape: LongCrate
  pose: [17.763, 13.797, 2.917]
- shape: LanternTwinLeft
  pose: [2.308, 19.316, 0.27]
- shape: StepL
  pose: [29.538, 18.184, 3.371]
- shape: LanternTwinBack
  pose: [28.6, 16.838, 0.196]
- shape: BoxTwinBack
  pose: [9.033, 3.735, 3.197]
- shape: LongCrate
  pose: [7.675, 17.474, 0.279]
- shape: LanternTwinLeft
  pose: [29.383, 9.318, 4.416]
- shape: BoxTwinLeft
  pose: [11.915, 1.217, 3.28]
- shape: RedPost
  pose: [20.326, 1.935, 0.034]
- shape: LanternTwinLeft
  pose: [1.632, 17.272, 1.332]
- shape: LongCrate
  pose: [8.973, 10.075, 1.846]
- shape: GreenCube
  pose: [5.671, 0.961, 3.076]
- shape: LongCrate
  pose: [29.217, 7.326, -0.041]
- shape: LanternTwinLeft
  pose: [8.394, 0.534, 4.754]
- shape: TwinOrange
  pose: [4.198, 13.993, -0.069]
- shape: LanternTwinBack
  pose: [26.216, 4.779, 3.351]
- shape: GreenCube
  pose: [14.807, 13.603, -0.191]
- shape: LanternTwinBack
  pose: [23.443, 0.421, 3.162]
- shape: LanternTwinBack
  pose: [8.554, 16.367, 3.003]
- shape: LanternTwinLeft
  pose: [21.503, 4.267, 0.266]
- shape: TwinBlueFront
  pose: [10.088, 1.301, 0.088]
- shape: CyanPost
  pose: [6.649, 13.636, 0.126]
- shape: LanternTwinBack
  pose: [16.268, 6.938, 0.293]
- shape: StepL
  pose: [13.718, 10.802, 0.24]
- shape: CyanPost
  pose: [19.303, 6.678, -0.246]
- shape: StepL
  pose: [25.127, 3.585, 3.415]
- shape: TargetBox
  pose: [0.82, 19.365, 4.453]
- shape: GreenCube
  pose: [8.739, 7.178, 3.319]
- shape: RedPost
  pose: [2.021, 0.482, 1.334]
- shape: LongCrate
  pose: [24.401, 19.541, 0.226]
- shape: LanternTwinLeft
  pose: [26.146, 18.685, 1.312]
- shape: LanternTwinLeft
  pose: [20.184, 17.065, 3.336]
- shape: LongCrate
  pose: [13.83, 1.479, 0.202]
- shape: LanternTwinLeft
  pose: [2.929, 13.556, 1.622]
- shape: TargetBox
  pose: [7.432, 3.879, 3.061]
- shape: CyanPost
  pose: [21.981, 10.873, 1.462]
- shape: TargetBox
  pose: [4.308, 10.163, 2.953]
- shape: LanternTwinLeft
  pose: [15.133, 4.154, 3.189]
- shape: LanternTwinBack
  pose: [13.015, 4.29, 0.123]
- shape: RedPost
  pose: [16.545, 3.59, 3.039]
- shape: BoxTwinBack
  pose: [1.518, 13.388, 0.164]
- shape: TwinBlueFront
  pose: [22.56, 13.328, 1.853]
- shape: LanternTwinBack
  pose: [14.213, 7.76, 0.297]
- shape: GreenCube
  pose: [15.985, 10.632, 3.144]
- shape: BoxTwinBack
  pose: [26.213, 15.518, 4.512]
obstacles:
- size: [4.54, 1.2, 1.0]
  pose: [4.438, 2.345, 0.0]
- size: [4.5, 1.2, 1.0]
  pose: [10.751, 2.345, 0.0]
- size: [4.6, 1.2, 1.0]
  pose: [17.012, 2.345, 0.0]
- size: [4.62, 1.2, 1.0]
  pose: [23.086, 2.345, 0.0]
- size: [1.87, 1.2, 1.0]
  pose: [27.757, 2.345, 0.0]
- size: [4.54, 1.2, 1.0]
  pose: [4.438, 5.461, 0.0]
- size: [4.5, 1.2, 1.0]
  pose: [10.751, 5.461, 0.0]
- size: [4.6, 1.2, 1.0]
  pose: [17.012, 5.461, 0.0]
- size: [4.62, 1.2, 1.0]
  pose: [23.086, 5.461, 0.0]
- size: [1.87, 1.2, 1.0]
  pose: [27.757, 5.461, 0.0]
- size: [4.54, 1.2, 1.0]
  pose: [4.438, 8.771, 0.0]
- size: [4.5, 1.2, 1.0]
  pose: [10.751, 8.771, 0.0]
- size: [4.6, 1.2, 1.0]
  pose: [17.012, 8.771, 0.0]
- size: [4.62, 1.2, 1.0]
  pose: [23.086, 8.771, 0.0]
- size: [1.87, 1.2, 1.0]
  pose: [27.757, 8.771, 0.0]
- size: [4.54, 1.2, 1.0]
  pose: [4.438, 11.949, 0.0]
- size: [4.5, 1.2, 1.0]
  pose: [10.751, 11.949, 0.0]
- size: [4.6, 1.2, 1.0]
  pose: [17.012, 11.949, 0.0]
- size: [4.62, 1.2, 1.0]
  pose: [23.086, 11.949, 0.0]
- size: [1.87, 1.2, 1.0]
  pose: [27.757, 11.949, 0.0]
- size: [4.54, 1.2, 1.0]
  pose: [4.438, 15.024, 0.0]
- size: [4.5, 1.2, 1.0]
  pose: [10.751, 15.024, 0.0]
- size: [4.6, 1.2, 1.0]
  pose: [17.012, 15.024, 0.0]
- size: [4.62, 1.2, 1.0]
  pose: [23.086, 15.024, 0.0]
- size: [1.87, 1.2, 1.0]
  pose: [27.757, 15.024, 0.0]
- size: [4.54, 1.2, 1.0]
  pose: [4.438, 18.077, 0.0]
- size: [4.5, 1.2, 1.0]
  pose: [10.751, 18.077, 0.0]
- size: [4.6, 1.2, 1.0]
  pose: [17.012, 18.077, 0.0]
- size: [4.62, 1.2, 1.0]
  pose: [23.086, 18.077, 0.0]
- size: [1.87, 1.2, 1.0]
  pose: [27.757, 18.077, 0.0]
shapes: [../search/search-shapes.ttl]

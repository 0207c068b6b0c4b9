# kbsearch scenario generate --objects 45 --seed 305 --aoi 30,20 --layout warehouse --name warehouse05
name: warehouse05
seed: 1179521092
aoi: [30.0, 20.0]
robot: [0.942, 10.902, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [15.377, 0.607, 1.457]
- shape: GreenCube
  pose: [12.174, 19.15, 4.796]
- shape: LongCrate
  pose: [5.25, 0.707, 1.841]
- shape: TwinOrange
  pose: [5.763, 18.459, 1.413]
- shape: TwinOrange
  pose: [25.509, 17.845, 4.888]
- shape: TwinBlueFront
  pose: [14.804, 6.601, 4.996]
- shape: TallPillar
  pose: [9.696, 3.49, 3.278]
- shape: GreenCube
  pose: [21.973, 12.518, 3.017]
- shape: TwinBlueFront
  pose: [20.29, 1.024, -0.032]
- shape: TwinBlueFront
  pose: [11.584, 9.692, 3.336]
- shape: TwinBlueFront
  pose: [23.061, 3.502, 0.148]
- shape: TwinBlueFront
  pose: [25.819, 16.722, 1.388]
- shape: TallPillar
  pose: [3.896, 15.646, 3.233]
- shape: TallPillar
  pose: [5.157, 9.996, 3.064]
- shape: TwinBlueFront
  pose: [13.743, 18.391, 3.312]
- shape: StepL
  pose: [5.639, 6.256, 3.303]
- shape: RedPost
  pose: [28.502, 18.393, 1.726]
- shape: LongCrate
  pose: [5.632, 15.147, 3.216]
- shape: TwinBlueFront
  pose: [20.422, 15.569, 3.181]
- shape: GreenCube
  pose: [6.884, 12.564, 4.706]
- shape: GreenCube
  pose: [4.64, 6.506, 1.406]
- shape: TwinOrange
  pose: [1.865, 18.287, 0.049]
- shape: GreenCube
  pose: [11.022, 18.502, 3.432]
- shape: RedPost
  pose: [12.34, 3.244, 1.59]
- shape: TwinBlueFront
  pose: [6.234, 3.392, 4.72]
- shape: RedPost
  pose: [7.776, 12.264, 1.521]
- shape: LongCrate
  pose: [25.142, 3.45, 4.89]
- shape: TwinOrange
  pose: [26.226, 12.462, 0.06]
- shape: TwinBlueFront
  pose: [7.932, 6.121, 1.74]
- shape: RedPost
  pose: [12.342, 6.374, 0.194]
- shape: StepL
  pose: [7.648, 0.602, 3.276]
- shape: TwinOrange
  pose: [16.213, 3.49, 0.145]
- shape: RedPost
  pose: [13.941, 0.557, -0.0]
- shape: TwinBlueFront
  pose: [18.782, 12.394, 0.21]
- shape: TwinOrange
  pose: [10.702, 6.237, -0.205]
- shape: RedPost
  pose: [23.298, 15.246, 1.868]
- shape: RedPost
  pose: [25.59, 6.822, 4.932]
- shape: GreenCube
  pose: [0.79, 17.979, 4.499]
- shape: LongCrate
  pose: [16.815, 6.797, 3.271]
- shape: RedPost
  pose: [9.136, 14.864, 4.923]
- shape: TwinBlueFront
  pose: [19.146, 15.786, 4.592]
- shape: TwinBlueFront
  pose: [27.436, 9.177, 4.951]
- shape: TwinOrange
  pose: [14.557, 19.353, 1.373]
- shape: StepL
  pose: [26.612, 15.507, 1.429]
- shape: StepL
  pose: [17.623, 2.845, -0.087]
obstacles:
- size: [6.74, 1.2, 1.0]
  pose: [5.342, 2.163, 0.0]
- size: [6.51, 1.2, 1.0]
  pose: [13.558, 2.163, 0.0]
- size: [6.64, 1.2, 1.0]
  pose: [21.674, 2.163, 0.0]
- size: [1.86, 1.2, 1.0]
  pose: [27.685, 2.163, 0.0]
- size: [6.74, 1.2, 1.0]
  pose: [5.342, 4.998, 0.0]
- size: [6.51, 1.2, 1.0]
  pose: [13.558, 4.998, 0.0]
- size: [6.64, 1.2, 1.0]
  pose: [21.674, 4.998, 0.0]
- size: [1.86, 1.2, 1.0]
  pose: [27.685, 4.998, 0.0]
- size: [6.74, 1.2, 1.0]
  pose: [5.342, 8.007, 0.0]
- size: [6.51, 1.2, 1.0]
  pose: [13.558, 8.007, 0.0]
- size: [6.64, 1.2, 1.0]
  pose: [21.674, 8.007, 0.0]
- size: [1.86, 1.2, 1.0]
  pose: [27.685, 8.007, 0.0]
- size: [6.74, 1.2, 1.0]
  pose: [5.342, 11.03, 0.0]
- size: [6.51, 1.2, 1.0]
  pose: [13.558, 11.03, 0.0]
- size: [6.64, 1.2, 1.0]
  pose: [21.674, 11.03, 0.0]
- size: [1.86, 1.2, 1.0]
  pose: [27.685, 11.03, 0.0]
- size: [6.74, 1.2, 1.0]
  pose: [5.342, 13.963, 0.0]
- size: [6.51, 1.2, 1.0]
  pose: [13.558, 13.963, 0.0]
- size: [6.64, 1.2, 1.0]
  pose: [21.674, 13.963, 0.0]
- size: [1.86, 1.2, 1.0]
  pose: [27.685, 13.963, 0.0]
- size: [6.74, 1.2, 1.0]
  pose: [5.342, 17.264, 0.0]
- size: [6.51, 1.2, 1.0]
  pose: [13.558, 17.264, 0.0]
- size: [6.64, 1.2, 1.0]
  pose: [21.674, 17.264, 0.0]
- size: [1.86, 1.2, 1.0]
  pose: [27.685, 17.264, 0.0]

# kbsearch scenario generate --objects 30 --seed 301 --aoi 20,15 --layout warehouse --name warehouse01
name: warehouse01
seed: 543379065
aoi: [20.0, 15.0]
robot: [0.766, 11.195, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [13.096, 10.855, 4.551]
- shape: RedPost
  pose: [3.373, 13.601, 1.397]
- shape: TallPillar
  pose: [10.763, 13.288, 1.558]
- shape: TwinBlueFront
  pose: [4.996, 7.331, -0.064]
- shape: RedPost
  pose: [19.384, 9.381, 4.607]
- shape: GreenCube
  pose: [16.31, 0.655, 0.057]
- shape: TwinBlueFront
  pose: [19.387, 0.935, 0.096]
- shape: TwinOrange
  pose: [3.057, 4.491, 3.252]
- shape: GreenCube
  pose: [9.878, 5.359, 4.758]
- shape: TwinOrange
  pose: [18.942, 10.602, 3.0]
- shape: TallPillar
  pose: [2.367, 13.415, 0.121]
- shape: StepL
  pose: [9.464, 8.294, 1.697]
- shape: RedPost
  pose: [6.757, 3.527, 3.226]
- shape: TwinBlueFront
  pose: [12.389, 13.3, 1.662]
- shape: LongCrate
  pose: [12.151, 14.558, 0.053]
- shape: TwinOrange
  pose: [9.817, 2.051, 4.801]
- shape: GreenCube
  pose: [6.881, 0.873, 4.796]
- shape: LongCrate
  pose: [19.055, 11.574, 1.351]
- shape: TallPillar
  pose: [12.418, 0.996, 1.284]
- shape: GreenCube
  pose: [18.408, 7.456, -0.222]
- shape: TwinBlueFront
  pose: [17.314, 10.237, 2.945]
- shape: RedPost
  pose: [10.734, 7.52, 4.608]
- shape: RedPost
  pose: [19.342, 13.062, 4.789]
- shape: LongCrate
  pose: [9.182, 1.144, 0.167]
- shape: TallPillar
  pose: [3.151, 0.658, 2.871]
- shape: GreenCube
  pose: [16.216, 7.204, 4.857]
- shape: TallPillar
  pose: [16.598, 14.082, 2.848]
- shape: RedPost
  pose: [9.557, 11.008, 3.163]
- shape: RedPost
  pose: [11.078, 10.752, 0.229]
- shape: TwinBlueFront
  pose: [6.553, 7.191, -0.167]
obstacles:
- size: [6.71, 1.2, 1.0]
  pose: [5.341, 2.48, 0.0]
- size: [8.14, 1.2, 1.0]
  pose: [14.429, 2.48, 0.0]
- size: [6.71, 1.2, 1.0]
  pose: [5.341, 5.812, 0.0]
- size: [8.14, 1.2, 1.0]
  pose: [14.429, 5.812, 0.0]
- size: [6.71, 1.2, 1.0]
  pose: [5.341, 8.889, 0.0]
- size: [8.14, 1.2, 1.0]
  pose: [14.429, 8.889, 0.0]
- size: [6.71, 1.2, 1.0]
  pose: [5.341, 11.975, 0.0]
- size: [8.14, 1.2, 1.0]
  pose: [14.429, 11.975, 0.0]

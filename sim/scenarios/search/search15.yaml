# kbsearch scenario generate --objects 8 --seed 215 --aoi 14,10 --layout dead-ends --target Lantern --shapes search-shapes.ttl --name search15
name: search15
seed: 391678102
aoi: [14.0, 10.0]
robot: [0.901, 7.423, 0.0]
target: Lantern
objects:
- shape: Lantern
  pose: [4.448, 2.972, 0.254]
- shape: StepL
  pose: [13.276, 3.407, 4.467]
- shape: TwinBlueFront
  pose: [3.962, 3.575, 3.15]
- shape: LanternTwinLeft
  pose: [10.074, 3.418, -0.181]
- shape: StepL
  pose: [7.368, 3.81, 3.206]
- shape: TwinBlueFront
  pose: [1.723, 2.825, -0.131]
- shape: LanternTwinBack
  pose: [10.7, 4.076, 0.202]
- shape: LanternTwinLeft
  pose: [10.873, 7.593, 3.377]
obstacles:
- size: [6.09, 0.6, 1.0]
  pose: [5.011, 5.758, 0.0]
- size: [3.97, 0.6, 1.0]
  pose: [11.217, 5.758, 0.0]
- size: [0.3, 4.13, 1.0]
  pose: [3.13, 3.385, 0.0]
- size: [0.3, 2.73, 1.0]
  pose: [3.13, 7.434, 0.0]
- size: [0.3, 5.44, 1.0]
  pose: [6.069, 2.729, 0.0]
- size: [0.3, 2.9, 1.0]
  pose: [6.069, 7.519, 0.0]
- size: [0.3, 4.35, 1.0]
  pose: [8.832, 3.271, 0.0]
- size: [0.3, 2.86, 1.0]
  pose: [8.832, 7.497, 0.0]
- size: [0.3, 4.12, 1.0]
  pose: [11.547, 3.386, 0.0]
- size: [0.3, 2.68, 1.0]
  pose: [11.547, 7.409, 0.0]
shapes: [search-shapes.ttl]

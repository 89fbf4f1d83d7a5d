# RoboCup Humanoid KidSize field of the current rules (REFERENCE "Fields"), white goals, no poles.
# Field frame: origin at the centre mark, x towards the opponent goal, y left, z up; SI units.
# Lengths are between line centres.
name: kidsize-2024
length: 9.0
width: 6.0
lineWidth: 0.05
borderStripWidth: 1.0       # the rules' minimum
centreCircleDiameter: 1.5
goalArea: {length: 1.0, width: 3.0}
penaltyArea: {length: 2.0, width: 5.0}
penaltyMarkDistance: 1.5
ball:
  diameter: 0.15            # assumption: FIFA size 1 ball
  rollingDeceleration: 0.5  # assumption: m/s^2 on artificial turf
  restitution: 0.3          # assumption
colours:
  carpet: [40, 140, 50]
  line: [255, 255, 255]
  # assumption: the rules' ball is mostly white; it is drawn orange so that the same colour-based
  # vision runs on both fields.
  ball: [255, 120, 0]
  robot: [20, 20, 20]
  background: [170, 170, 180]
  floor: [120, 110, 100]
  white: [245, 245, 245]
goals:
  own:
    colour: white
    width: 2.6              # clear width between the posts
    postDiameter: 0.1       # assumption (rules allow up to 12 cm)
    crossbarHeight: 1.2
    depth: 0.6
  opponent:
    colour: white
    width: 2.6
    postDiameter: 0.1
    crossbarHeight: 1.2
    depth: 0.6
poles: []
obstacles: []

# RoboCup Humanoid KidSize field of 2011, the one the paper's robots played on.
# Field frame: origin at the centre mark, x towards the yellow (opponent) goal, y left, z up; SI units.
# Lengths are between line centres. Where the paper and REFERENCE are silent, values follow the
# Humanoid League rules of that era as far as we know them; each such value says "assumption".
name: kidsize-2011
length: 6.0                 # paper: 6 x 4 m
width: 4.0
lineWidth: 0.05             # 5 cm white lines
borderStripWidth: 0.7       # assumption: 0.7 m of carpet outside the lines (2010/2011 rules)
centreCircleDiameter: 1.2   # assumption (2011 rules)
goalArea: {length: 0.6, width: 2.2}   # assumption (2011 rules); no penalty area on this field
penaltyMarkDistance: 1.8    # assumption: from the goal line (2011 rules)
ball:
  diameter: 0.065           # assumption: an orange tennis ball, as KidSize used then
  rollingDeceleration: 0.4  # assumption: m/s^2, a tennis ball on short-pile carpet
  restitution: 0.3          # assumption: share of speed kept when bouncing off the border
colours:                    # sRGB 0-255; names used below and by the renderer
  carpet: [40, 140, 50]
  line: [255, 255, 255]
  ball: [255, 120, 0]       # orange
  robot: [20, 20, 20]       # robots and obstacle poles are black
  background: [170, 170, 180]  # the hall above the horizon: grey, distinct from green and black
  floor: [120, 110, 100]    # the floor beyond the carpet
  yellow: [240, 210, 20]
  blue: [20, 70, 210]
goals:
  own:                      # at -x
    colour: blue
    width: 1.5              # paper: 1.5 m, taken as the clear width between the posts
    postDiameter: 0.1       # assumption
    crossbarHeight: 0.9     # paper: 0.9 m, the crossbar's top
    depth: 0.5              # paper: 0.5 m deep
  opponent:                 # at +x
    colour: yellow
    width: 1.5
    postDiameter: 0.1
    crossbarHeight: 0.9
    depth: 0.5
poles:
  # Paper/REFERENCE: 20 cm diameter, three 20 cm bands, beside the field at the ends of the centre
  # line. Assumptions: 0.4 m outside the touch lines; bands start at the ground (no white base);
  # yellow-blue-yellow on the left (+y) when facing the yellow goal. Bands list bottom to top.
  - {position: [0.0, 2.4], diameter: 0.2, bandHeight: 0.2, bands: [yellow, blue, yellow]}
  - {position: [0.0, -2.4], diameter: 0.2, bandHeight: 0.2, bands: [blue, yellow, blue]}
obstacles: []

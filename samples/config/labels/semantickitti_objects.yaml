# SemanticKITTI → object classes (§6.6): the countable things standing above the ground, for
# object samples (pcl_terrain::io::loadObjectSamples). Keys are the semantic ids (lower 16 bits of
# a .label value); a point of an id not listed belongs to no object. Cars and persons carry
# instance ids (upper 16 bits); trunks, poles and signs do not, and their objects are the
# connected parts of their points (docs/real-data.md).
classes: [car, person, trunk, pole, traffic-sign]
labels:
  10: car
  252: car          # moving-car
  30: person
  31: person        # bicyclist
  32: person        # motorcyclist
  253: person       # moving-bicyclist
  254: person       # moving-person
  255: person       # moving-motorcyclist
  71: trunk
  80: pole
  81: traffic-sign

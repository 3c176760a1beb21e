# A case file with nothing but comments.
# aircraft:
#   mass: 7400 kg

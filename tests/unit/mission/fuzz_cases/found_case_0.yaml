{x: 1}: 2
# The MOOS-IvP "alpha" mission for Forehand: one vessel deploye
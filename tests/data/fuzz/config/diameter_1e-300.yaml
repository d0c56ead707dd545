rocket:
  diameter: 1e-300 m

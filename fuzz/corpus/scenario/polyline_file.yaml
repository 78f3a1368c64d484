terrain:
  type: polyline
  file: step.csv

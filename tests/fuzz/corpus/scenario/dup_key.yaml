scenario:
  name: a
scenario:
  name: b

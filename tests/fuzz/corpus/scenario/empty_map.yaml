scenario:

# yaml-language-server: $schema=../docs/uavsim.schema.json
# A storage yard 100 m long and 50 m wide: two warehouses the planner knows of along its sides
# and, across the way between them, objects of several shapes its prior map does not hold
# (`known: false`) that only a range sensor finds in flight: a stack of containers lower than
# the flight is high plus the inflation (over or around it), a crane mast, a row of lamp posts
# and a fence panel (scenarios/batch_replan_yard.yaml).
world:
  name: replan_yard
  bounds: {min: [0, 0, 0], max: [100, 50, 25]}
  ground: {height: 0.0}
  objects:
    - {name: warehouse_s, class: building, box: {size: [40, 10, 9]}, position: [40, 5, 4.5]}
    - {name: warehouse_n, class: building, box: {size: [30, 8, 12]}, position: [60, 46, 6]}
    - {name: containers, class: generic, known: false, box: {size: [2.5, 12, 5.2]},
       position: [28, 25, 2.6]}
    - {name: crane_mast, class: tower, known: false, cylinder: {radius: 1.0, height: 22},
       position: [45, 27, 11]}
    - {name: lamp_1, class: generic, known: false, cylinder: {radius: 0.15, height: 10},
       position: [60, 21, 5]}
    - {name: lamp_2, class: generic, known: false, cylinder: {radius: 0.15, height: 10},
       position: [60, 25, 5]}
    - {name: lamp_3, class: generic, known: false, cylinder: {radius: 0.15, height: 10},
       position: [60, 29, 5]}
    - {name: fence, class: generic, known: false, box: {size: [0.2, 10, 3]},
       position: [74, 24, 1.5], rpy_deg: [0, 0, 20]}

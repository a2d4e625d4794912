sc“## The potential-field ction study's mission (inspection_astar_pid.ttart inside the landing site's U of wal T¥e inspection study's a 1 m grid from
# (0,ls
 0‘ar:
, 10) t#o
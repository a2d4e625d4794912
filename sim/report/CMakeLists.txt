# What a run or a batch writes: summary.json, CSV files, HTML reports and their SVG plots.
uavsim_room(uavsim_report)
target_link_libraries(uavsim_report PUBLIC uavsim_sim nlohmann_json::nlohmann_json)

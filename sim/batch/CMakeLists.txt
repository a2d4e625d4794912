# Monte Carlo batches: run sampling, the runner, runs.csv, manifests, shards and merging.
uavsim_room(uavsim_batch)
target_link_libraries(uavsim_batch PUBLIC uavsim_report uavsim_flight
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)

# uavsim tune: scenario parameters tuned by Monte Carlo optimisation (NLopt), objectives and
# constraints over a batch summary's keys (muparser), every candidate a batch.
uavsim_room(uavsim_tune)
target_link_libraries(uavsim_tune PUBLIC uavsim_batch
  PRIVATE PkgConfig::NLOPT muparser::muparser nlohmann_json::nlohmann_json)

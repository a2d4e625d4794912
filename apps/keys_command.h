#pragma once

#include <string>

namespace uavsim::apps {

// `uavsim keys [PREFIX] [--json]`: every key of scenario and world files the loader accepts
// (sim/scenario/key_tables.h), with type, unit, default, limits and what it does; only those
// whose dotted path starts with PREFIX (with or without its file's "scenario." or "world."). --json
// prints the tables for tools (docs/format.md and docs/uavsim.schema.json are written from it by
// tools/format_reference.py).
int keysCommand(const std::string& prefix, bool json);

}  // namespace uavsim::apps

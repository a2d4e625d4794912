#pragma once

#include <string>

namespace uavsim::sim {

// A word for a POSIX shell command line (the replay commands of reports and batches): as it
// is when it holds only safe characters, else in single quotes with any ' written '\''.
std::string shellQuote(const std::string& word);

}  // namespace uavsim::sim

#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

namespace uavsim::sim {

// Every key of scenario and world files, section by section: the loader's MapReader takes the
// keys a section allows from here (an unknown key is refused against this table), and
// `uavsim keys --json` prints it for tools/format_reference.py, which writes docs/format.md and
// docs/uavsim.schema.json from it. tests/sim/scenario/key_tables_test.cc holds the types,
// defaults, limits and choices written here to what the loader really reads.

enum class KeyType {
  kNumber,                 // a finite number
  kInteger,                // an integer
  kSeed,                   // an integer in [0, 2^64 - 1]
  kBoolean,                // true | false
  kString,                 // text
  kName,                   // non-empty text of at most 128 bytes (names fill folders and reports)
  kPath,                   // a file, relative to the folder of the file that names it
  kEnum,                   // one of `limits` ("a | b | c")
  kVec3,                   // [x, y, z]
  kPair,                   // [a, b]
  kPoints,                 // a sequence of [x, y, z]
  kStrings,                // a sequence of text
  kMap,                    // a section of keys: the section at `path.name`
  kList,                   // a sequence of sections: the section at `path.name[]`
  kNumberOrVec3,           // a number (the same on every axis) or [x, y, z]
  kNumberOrPair,           // a number (both the same) or [a, b]
  kEnumOrMap,              // one of `limits`, or the section at `path.name`
  kNoneOrMap,              // none, or the section at `path.name`
  kIntegerOrAll,           // an integer, or all
  kIntegerOrUntilReserve,  // an integer, or until_reserve
};

struct KeySpec {
  std::string_view name;
  KeyType type;
  std::string_view unit;           // SI, as written in files ("m", "m/s", "deg"); empty: none
  std::string_view default_value;  // a literal of the type, or words ("by type"); empty: none
  std::string_view limits;  // "> 0", ">= 0", "[lo, hi]", "(lo, hi]"; kEnum: "a | b"; or words
  std::string_view description;
  bool required = false;
  // Read only when a sibling key says so: "KEY=VALUE" or "KEY" (given); refused otherwise.
  // With `required`, required exactly then.
  std::string_view only_when = {};
  // Required unless this sibling key is given ("voxels": a voxel file places itself).
  std::string_view required_unless = {};
};

struct KeySection {
  std::string_view path;  // "scenario.sim"; an element of a sequence: "world.objects[]"
  std::string_view title;
  std::span<const KeySpec> keys;
  std::string_view exactly_one_of = {};  // "box | sphere": a section that takes exactly one of them
};

// An enum key's choices, "a | b | c", from the names of a table's rows (the planner types, the
// controller presets), built at compile time as the tables are.
template <const auto& kTable>
inline constexpr auto kChoiceText = [] {
  constexpr std::size_t size = [] {
    std::size_t n = 0;
    for (const auto& row : kTable) n += row.name.size() + 3;
    return n - 3;
  }();
  std::array<char, size> out{};
  std::size_t at = 0;
  for (const auto& row : kTable) {
    if (at != 0) {
      for (const char c : std::string_view(" | ")) out[at++] = c;
    }
    for (const char c : row.name) out[at++] = c;
  }
  return out;
}();
template <const auto& kTable>
inline constexpr std::string_view kChoices(kChoiceText<kTable>.data(), kChoiceText<kTable>.size());

// Every section of both file kinds, parents before children.
std::span<const KeySection> keySections();

// The section at `path`, where indices into sequences ("world.objects.3") count as "[]";
// nullptr when no table has it.
const KeySection* findKeySection(std::string_view path);

// The key type's name in `uavsim keys --json` ("number", "vec3", "number_or_vec3", ...).
std::string_view keyTypeName(KeyType type);

}  // namespace uavsim::sim

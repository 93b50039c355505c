// Splitting Nastran bulk data text into logical cards (private to the reader).
//
// A card is its first physical line plus the continuation lines after it (a line whose
// first field is blank or starts with '+' or '*'). Fields are kept as text with the line
// they came from; fields[0] is Nastran field 2 of the first line. Each small-field line
// gives 8 field slots and each large-field line 4, so a large card's pair of lines lines
// up with one small line. A line shorter than its slots gives fewer fields: fields.size()
// tells a blank field (present, empty text) from a missing one (card ended before it).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "armando/geometry/nastran_reader.hpp"

namespace armando::geometry::detail {

struct NastranField {
  std::string text;  // blanks stripped
  int line = 0;
};

struct NastranCard {
  std::string name;  // upper case, without the large-field '*'
  bool large = false;
  std::string file;
  int line = 0;  // first physical line
  std::vector<NastranField> fields;
};

using CardHandler = std::function<void(const NastranCard&)>;

struct SplitSummary {
  bool saw_enddata = false;
  std::size_t cards = 0;
  int last_line = 0;  // last line read in the top file
};

// Calls `on_card` for every card of `text` (and of the files it INCLUDEs), in order.
SplitSummary split_nastran_cards(std::string_view text, const std::string& file,
                                 const NastranOptions& options, const CardHandler& on_card);

}  // namespace armando::geometry::detail

#pragma once
/// @file align_by_id.h
/// Per-person state carried from one id list to the next (the plan predictor's plans, sumo_coupling.inc):
/// a person in both lists keeps its item, a new one starts from a default item, and the items of persons
/// that left are dropped. Sorted lists (SUMO's) are merged (users/sorted_id_merge.h): while a crowd of
/// 20,000 departs the list changes every step, and hashing every id cost 9 ms a step (the merge 2.3 ms,
/// when the items are pointers). Lists in any other order are matched by hashing.

#include "users/sorted_id_merge.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace cosim::detail {

/// Reorders `items` (one per id of `known_ids`, in that order) to `ids`, and sets `known_ids` to `ids`.
/// `buffer` is scratch swapped with `items` and left empty (a caller that keeps it reuses its storage).
/// Ids must be unique within each list.
template <class Item>
void align_by_id(const std::vector<std::string>& ids, std::vector<std::string>& known_ids, std::vector<Item>& items,
                 std::vector<Item>& buffer) {
  buffer.resize(ids.size());
  if (std::is_sorted(ids.begin(), ids.end()) && std::is_sorted(known_ids.begin(), known_ids.end())) {
    merge_sorted_ids(
        known_ids, ids, [&](std::size_t i, std::size_t j) { buffer[i] = std::move(items[j]); },
        [&](std::size_t i) { buffer[i] = Item{}; }, [](std::size_t) {});
  } else {
    std::unordered_map<std::string_view, std::size_t> index_of;
    index_of.reserve(known_ids.size());
    for (std::size_t k = 0; k < known_ids.size(); ++k) index_of.emplace(known_ids[k], k);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const auto found = index_of.find(ids[i]);
      buffer[i] = found != index_of.end() ? std::move(items[found->second]) : Item{};
    }
  }
  items.swap(buffer);
  buffer.clear();  // the items of those who left go now, not at the next call (the storage stays)
  known_ids = ids;
}

}  // namespace cosim::detail

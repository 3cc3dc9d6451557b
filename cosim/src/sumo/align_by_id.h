#pragma once
/// @file align_by_id.h
/// Per-person state carried from one id list to the next (the plan predictor's plans, sumo_coupling.inc):
/// a person in both lists keeps its item, a new one starts from a default item, and the items of persons
/// that left are dropped. Why a merge: SUMO lists persons in id order, and from one step to the next the
/// list only gains joiners and loses leavers, so the two sorted lists are merged with string comparisons
/// on contiguous memory; while a crowd of 20,000 departs the list changes every step, and hashing every id
/// cost 9 ms a step (the merge 2.3 ms, when the items are pointers). Lists in any other order are matched
/// by hashing.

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
    std::size_t j = 0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      while (j < known_ids.size() && known_ids[j] < ids[i]) ++j;
      const bool kept = j < known_ids.size() && known_ids[j] == ids[i];
      buffer[i] = kept ? std::move(items[j++]) : Item{};
    }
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

#pragma once
/// @file sorted_id_merge.h
/// Walking one step's id list against the last one's. SUMO lists persons in id order (its person table
/// is a std::map), and from one step to the next the list only gains joiners and loses leavers: merging
/// the two sorted lists finds both with one string comparison per person on contiguous memory, where
/// hashing every id cost 9 ms a step at 20,000 walkers. The crowd's id-to-index map (crowd.cpp) and the
/// plan predictor's plans (sumo/align_by_id.h) both follow the crowd this way.

#include <cstddef>
#include <string>
#include <vector>

namespace cosim::detail {

/// Walks `ids` and `previous`, each sorted and without repeats, in step: `kept(i, j)` for an id at
/// ids[i] and previous[j], `joined(i)` for one in `ids` only, `left(j)` for one in `previous` only.
/// Calls come in the order of `ids`; a leaver is reported before the first id of `ids` after it.
template <class Kept, class Joined, class Left>
void merge_sorted_ids(const std::vector<std::string>& previous, const std::vector<std::string>& ids, Kept&& kept,
                      Joined&& joined, Left&& left) {
  std::size_t j = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    int order = 1;  // > 0: ids[i] is not in `previous` (a joiner)
    while (j < previous.size() && (order = previous[j].compare(ids[i])) < 0) left(j++);
    if (j < previous.size() && order == 0) {
      kept(i, j++);
    } else {
      joined(i);
    }
  }
  for (; j < previous.size(); ++j) left(j);
}

}  // namespace cosim::detail

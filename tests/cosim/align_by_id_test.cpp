// Per-person state carried between id lists (cosim/src/sumo/align_by_id.h, the plan predictor's plans):
// against a plain look-up of each id, on SUMO's sorted lists with joiners and leavers anywhere, and on
// lists in other orders (the hashing path).

#include "sumo/align_by_id.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace cosim::detail {
namespace {

// An item that says whose it is; a default one (a new person's) says so too.
struct Item {
  std::string owner = "new";
  int updates = 0;
};

TEST(AlignById, EachPersonInBothListsKeepsItsItemAndEveryJoinerStartsFromADefaultOne) {
  std::mt19937_64 rng(7);
  std::vector<std::string> pool;
  for (int k = 0; k < 400; ++k) pool.push_back(std::to_string(k * 7919 % 1000));  // ids out of numeric order
  for (int trial = 0; trial < 60; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const bool sorted = trial % 3 != 2;  // every third: shuffled lists (the hashing path)
    std::vector<std::string> known_ids, ids;
    for (const std::string& id : pool) {
      const auto draw = rng() % 4;
      if (draw != 0) known_ids.push_back(id);                // in the last list …
      if (draw == 1 ? rng() % 2 == 0 : draw != 0) ids.push_back(id);  // … and still, or left; or joining
      if (draw == 0 && rng() % 2 == 0) ids.push_back(id);
    }
    if (sorted) {
      std::sort(known_ids.begin(), known_ids.end());
      std::sort(ids.begin(), ids.end());
    } else {
      std::shuffle(known_ids.begin(), known_ids.end(), rng);
      std::shuffle(ids.begin(), ids.end(), rng);
    }
    if (trial == 0) known_ids.clear();  // the first call: everyone joins
    if (trial == 1) ids.clear();        // everyone left
    std::vector<Item> items;
    std::map<std::string, int> updates_of;
    for (const std::string& id : known_ids) {
      items.push_back({id, static_cast<int>(rng() % 100)});
      updates_of[id] = items.back().updates;
    }
    // A buffer holding stale items, as one reused from an earlier call does.
    std::vector<Item> buffer(rng() % 500, Item{"stale", -1});

    const std::vector<std::string> known_before = known_ids;
    align_by_id(ids, known_ids, items, buffer);

    EXPECT_EQ(known_ids, ids);
    EXPECT_TRUE(buffer.empty());  // nothing of those who left is kept
    ASSERT_EQ(items.size(), ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const bool was_known = std::find(known_before.begin(), known_before.end(), ids[i]) != known_before.end();
      if (was_known) {
        EXPECT_EQ(items[i].owner, ids[i]) << "at " << i;
        EXPECT_EQ(items[i].updates, updates_of[ids[i]]);
      } else {
        EXPECT_EQ(items[i].owner, "new") << ids[i] << " joined but got " << items[i].owner << "'s item";
        EXPECT_EQ(items[i].updates, 0);
      }
    }
  }
}

TEST(AlignById, AJoinerBeforeEveryKnownIdAndOneAfterThemAllAreNew) {
  std::vector<std::string> known_ids{"b", "c"}, ids{"a", "b", "c", "d"};
  std::vector<Item> items{{"b", 1}, {"c", 2}}, buffer;
  align_by_id(ids, known_ids, items, buffer);
  ASSERT_EQ(items.size(), 4U);
  EXPECT_EQ(items[0].owner, "new");
  EXPECT_EQ(items[1].owner, "b");
  EXPECT_EQ(items[2].owner, "c");
  EXPECT_EQ(items[3].owner, "new");
}

}  // namespace
}  // namespace cosim::detail

// The domain decomposition (drivers/setup/partition.hpp): whole bodies balanced, large bodies cut,
// one layer of ghosts, the same partition every time.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <algorithm>

#include "setup/partition.hpp"

namespace {
using crush::Partition;
using crush::partition_mesh;

// n x m unit zones from (x0, y0), as body b, appended
void add_block(std::vector<double>& x, std::vector<double>& y, std::vector<int>& zn, std::vector<int>& zb, int b,
               double x0, double y0, int n, int m, double h) {
  const int base = static_cast<int>(x.size());
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) x.push_back(x0 + h * i), y.push_back(y0 + h * j);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = base + j * (n + 1) + i;
      zn.insert(zn.end(), {a, a + 1, a + n + 2, a + n + 1});
      zb.push_back(b);
    }
}
}  // namespace

TEST(Partition, GrainsStayWholeAPlateIsCutAndTheLoadBalances) {
  // a plate of 40 x 20 zones (800) and 200 grains of 3 x 3 zones (1800) beside it, on 4 ranks:
  // a share is 650 zones, so the plate is cut (650 on one rank, the rest with grains), every
  // grain stays on one rank
  std::vector<double> x, y;
  std::vector<int> zn, zb;
  add_block(x, y, zn, zb, 0, 0.0, 0.0, 40, 20, 0.01);
  for (int g = 0; g < 200; ++g) add_block(x, y, zn, zb, 1 + g, 0.41 + 0.031 * (g % 20), 0.031 * (g / 20), 3, 3, 0.01);
  const Partition p = partition_mesh(x, y, zn, zb, 201, 4);
  std::map<int, std::set<int>> ranks_of;
  for (size_t z = 0; z < zb.size(); ++z) ranks_of[zb[z]].insert(p.zone_rank[z]);
  for (int g = 1; g <= 200; ++g) EXPECT_EQ(ranks_of[g].size(), 1u) << "grain " << g << " split";
  EXPECT_EQ(ranks_of[0].size(), 2u);  // the plate, more than a share: cut in two
  EXPECT_EQ(p.split_bodies, 1);
  EXPECT_LT(p.imbalance, 1.03);  // 9-zone grains quantise a 650-zone share to within ~1.4%
  long long zones = 0;
  for (const auto& s : p.share) {
    zones += s.zones;
    EXPECT_GT(s.zones, 0);
  }
  EXPECT_EQ(zones, static_cast<long long>(zb.size()));
  // the same partition every time
  const Partition q = partition_mesh(x, y, zn, zb, 201, 4);
  EXPECT_EQ(p.zone_rank, q.zone_rank);
}

TEST(Partition, OneBlockIsCutIntoCompactSlabsWithOneLayerOfGhosts) {
  // 120 x 10 zones on 3 ranks: three 40 x 10 slabs along x; each inner cut has a row of 10 ghost
  // zones on the side of the node owner (the lower rank owns the shared nodes)
  std::vector<double> x, y;
  std::vector<int> zn, zb;
  add_block(x, y, zn, zb, 0, 0.0, 0.0, 120, 10, 1.0);
  const Partition p = partition_mesh(x, y, zn, zb, 1, 3);
  for (int r = 0; r < 3; ++r) EXPECT_EQ(p.share[r].zones, 400);
  EXPECT_DOUBLE_EQ(p.imbalance, 1.0);
  for (int z = 0; z < 1200; ++z) EXPECT_EQ(p.zone_rank[z], (z % 120) / 40) << "zone " << z;
  // rank 0 owns the nodes on the cut x = 40 and so receives rank 1's first column of zones; rank 1
  // likewise rank 2's; rank 2 owns no shared node
  EXPECT_EQ(p.share[0].ghost_zones, 10);
  EXPECT_EQ(p.share[1].ghost_zones, 10);
  EXPECT_EQ(p.share[2].ghost_zones, 0);
  EXPECT_EQ(p.share[0].nodes, 41 * 11);
  EXPECT_EQ(p.share[1].nodes, 40 * 11);
  EXPECT_EQ(p.share[2].nodes, 40 * 11);
  // ghost nodes: rank 0 the far side of its ghost column (11); rank 1 the cut it does not own (11)
  // and its ghost column's far side (11); rank 2 the cut nodes rank 1 owns (11)
  EXPECT_EQ(p.share[0].ghost_nodes, 11);
  EXPECT_EQ(p.share[1].ghost_nodes, 22);
  EXPECT_EQ(p.share[2].ghost_nodes, 11);
  // slabs in a row: the end ones exchange with one neighbour, the middle one with two
  EXPECT_EQ(p.share[0].neighbours, 1);
  EXPECT_EQ(p.share[1].neighbours, 2);
  EXPECT_EQ(p.share[2].neighbours, 1);
  // one rank: everything on it, no ghosts
  const Partition one = partition_mesh(x, y, zn, zb, 1, 1);
  EXPECT_EQ(one.share[0].zones, 1200);
  EXPECT_EQ(one.share[0].ghost_zones, 0);
  EXPECT_EQ(one.split_bodies, 0);
  EXPECT_EQ(one.share[0].neighbours, 0);
}

TEST(Partition, EachRankHoldsEveryCornerOfItsNodesAndTheExchangeListsAgree) {
  // the grains and the plate on 5 ranks, and the block on 3: every owned node has every zone
  // around it on its rank (so its force gather is complete, in the one-process order: the local
  // zones are in ascending global id), every zone and node is owned once, and what a rank sends
  // a peer is what that peer receives from it, node for node in the same order
  struct Case {
    std::vector<double> x, y;
    std::vector<int> zn, zb;
    int bodies, ranks;
  };
  std::vector<Case> cases(2);
  add_block(cases[0].x, cases[0].y, cases[0].zn, cases[0].zb, 0, 0.0, 0.0, 40, 20, 0.01);
  for (int g = 0; g < 200; ++g)
    add_block(cases[0].x, cases[0].y, cases[0].zn, cases[0].zb, 1 + g, 0.41 + 0.031 * (g % 20), 0.031 * (g / 20), 3, 3, 0.01);
  cases[0].bodies = 201, cases[0].ranks = 5;
  add_block(cases[1].x, cases[1].y, cases[1].zn, cases[1].zb, 0, 0.0, 0.0, 120, 10, 1.0);
  cases[1].bodies = 1, cases[1].ranks = 3;
  for (const Case& c : cases) {
    const Partition p = partition_mesh(c.x, c.y, c.zn, c.zb, c.bodies, c.ranks);
    const auto meshes = crush::rank_meshes(p, c.zn);
    ASSERT_EQ(static_cast<int>(meshes.size()), c.ranks);
    std::vector<std::vector<int>> zones_of(c.x.size());
    for (size_t z = 0; z < c.zb.size(); ++z)
      for (int k = 0; k < 4; ++k) zones_of[c.zn[4 * z + k]].push_back(static_cast<int>(z));
    std::vector<int> zone_owners(c.zb.size(), 0), node_owners(c.x.size(), 0);
    for (const auto& m : meshes) {
      EXPECT_TRUE(std::is_sorted(m.zones.begin(), m.zones.end()));
      EXPECT_EQ(static_cast<int>(m.peers.size()), p.share[m.rank].neighbours);  // what crush check prints
      const std::set<int> here(m.zones.begin(), m.zones.end());
      for (size_t l = 0; l < m.zones.size(); ++l) {
        zone_owners[m.zones[l]] += m.zone_owned[l];
        for (int k = 0; k < 4; ++k) EXPECT_EQ(m.nodes[m.zone_nodes[4 * l + k]], c.zn[4 * m.zones[l] + k]);
      }
      for (size_t l = 0; l < m.nodes.size(); ++l) {
        if (!m.node_owned[l]) continue;
        ++node_owners[m.nodes[l]];
        for (int z : zones_of[m.nodes[l]]) EXPECT_TRUE(here.count(z)) << "rank " << m.rank << " node " << m.nodes[l] << " lacks zone " << z;
      }
      for (size_t q = 0; q < m.peers.size(); ++q) {
        const auto& peer = meshes[m.peers[q]];
        const auto at = std::find(peer.peers.begin(), peer.peers.end(), m.rank);
        ASSERT_NE(at, peer.peers.end());
        const size_t back = static_cast<size_t>(at - peer.peers.begin());
        std::vector<int> sent, got;
        for (int l : m.send[q]) {
          sent.push_back(m.nodes[l]);
          EXPECT_TRUE(m.node_owned[l]);
        }
        for (int l : peer.recv[back]) got.push_back(peer.nodes[l]);
        EXPECT_EQ(sent, got) << "rank " << m.rank << " -> " << peer.rank;
      }
    }
    for (int o : zone_owners) EXPECT_EQ(o, 1);
    for (int o : node_owners) EXPECT_EQ(o, 1);
  }
}

TEST(Partition, TwoLayersHoldEveryZoneBesideTheZonesThatActOnOwnedNodes) {
  // the edge viscosity's limiter reads the nodes beyond a zone's edges, which are nodes of the
  // zones beside it: with two layers, every zone that touches an owned node (owned or first-layer
  // ghost) has every zone sharing a node with it on the rank; with one layer some do not
  std::vector<double> x, y;
  std::vector<int> zn, zb;
  add_block(x, y, zn, zb, 0, 0.0, 0.0, 60, 30, 0.01);
  const int nz = static_cast<int>(zb.size()), nn = static_cast<int>(x.size());
  std::vector<std::vector<int>> node_zones(nn);
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) node_zones[zn[4 * z + k]].push_back(z);
  const Partition p = partition_mesh(x, y, zn, zb, 1, 4);
  for (int layers : {1, 2}) {
    int missing = 0;
    for (const crush::RankMesh& m : crush::rank_meshes(p, zn, layers)) {
      const std::set<int> held(m.zones.begin(), m.zones.end());
      for (size_t i = 0; i < m.nodes.size(); ++i) {
        if (!m.node_owned[i]) continue;
        for (int z : node_zones[m.nodes[i]])      // a zone acting on the owned node ...
          for (int k = 0; k < 4; ++k)
            for (int w : node_zones[zn[4 * z + k]])  // ... and every zone beside it
              missing += held.count(w) ? 0 : 1;
      }
    }
    if (layers == 1) EXPECT_GT(missing, 0);  // one layer is not enough for the limiter
    else EXPECT_EQ(missing, 0);
  }
}

TEST(Partition, ALayeredContactProblemIsCutAlongItsLayersSoEveryRankHasItsShareOfBoth) {
  // a plate of 40 x 30 zones (1200, 140 surface segments) and 200 grains of 3 x 3 zones beside it
  // (1800 zones, 12 segments each: 2400), the plate and the pack one after the other along x, as
  // the mesoscale case's layers. Cut across the layers (the longer side), one rank would have the
  // plate's zones and the other the grains' contact: each phase of the cycle then waits on the
  // rank with more of it. With the segments balanced beside the zones, the cut runs along the
  // layers, and each of 2 ranks has about half of both.
  std::vector<double> x, y;
  std::vector<int> zn, zb;
  add_block(x, y, zn, zb, 0, 0.0, 0.0, 40, 30, 0.01);
  for (int g = 0; g < 200; ++g) add_block(x, y, zn, zb, 1 + g, 0.41 + 0.031 * (g % 20), 0.031 * (g / 20), 3, 3, 0.01);
  std::vector<double> seg(zb.size(), 0.0);
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 40; ++i) seg[j * 40 + i] = (i == 0) + (i == 39) + (j == 0) + (j == 29);
  for (int g = 0; g < 200; ++g)
    for (int k = 0; k < 9; ++k) seg[1200 + 9 * g + k] = (k == 4) ? 0.0 : ((k % 2 == 0) ? 2.0 : 1.0);
  const Partition cut = partition_mesh(x, y, zn, zb, 201, 2, 1, seg);
  EXPECT_TRUE(cut.contact);
  EXPECT_LT(cut.imbalance, 1.05);
  EXPECT_LT(cut.contact_imbalance, 1.05);
  for (const auto& s : cut.share) EXPECT_GT(s.segments, 0.45 * 2540.0);
  // without the segments: across the layers, the zones balanced and the contact far from it
  const Partition zones_only = partition_mesh(x, y, zn, zb, 201, 2, 1);
  EXPECT_LT(zones_only.imbalance, 1.05);
  std::vector<double> per(2, 0.0);
  for (size_t z = 0; z < zb.size(); ++z) per[zones_only.zone_rank[z]] += seg[z];
  EXPECT_GT(std::max(per[0], per[1]) / (0.5 * (per[0] + per[1])), 1.3);
  const Partition again = partition_mesh(x, y, zn, zb, 201, 2, 1, seg);
  EXPECT_EQ(cut.zone_rank, again.zone_rank);
}

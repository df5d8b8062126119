#include "kernel_probes.hpp"

namespace crush_test {

class BodyForce : public crush::NodeForceContributor {
 public:
  BodyForce(double g, double cap) : g_(g), cap_(cap), cause_(crush::register_dt_cause("test_body_force")) {}
  const char* name() const override { return "test_body_force"; }
  bool adds_forces() const override { return true; }
  void apply(const crush::Mesh& mesh, const crush::ZoneState&, crush::Real) override { add_weight(mesh, g_); }
  crush::DtVote dt_vote() const override { return crush::DtVote{cap_, cause_, -1}; }
  static void add_weight(const crush::Mesh& mesh, double g) {
    const auto fy = mesh.node_fy, m = mesh.node_mass;
    Kokkos::parallel_for(
        "test::body_force", crush::RangePolicy(0, mesh.num_nodes), KOKKOS_LAMBDA(const int n) { fy(n) += m(n) * g; });
  }

 private:
  double g_, cap_;
  int cause_;
};

std::unique_ptr<crush::NodeForceContributor> make_body_force(double g, double cap) {
  return std::make_unique<BodyForce>(g, cap);
}

}  // namespace crush_test

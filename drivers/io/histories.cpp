// histories.h5: the tracer histories of a run, one group per tracer.
#include "io/h5io.hpp"
#include "io/output.hpp"

namespace crush {

const char* tracer_units(int f) {
  switch (f) {
    case kTrRho: return "g/cm^3";
    case kTrE: return "Mbar cm^3/g";
    case kTrChi: case kTrEpsP: return "";
    case kTrU: case kTrV: return "cm/us";
    default: return "Mbar";  // p, q, deviatoric and Cauchy stresses
  }
}

void write_histories_h5(const std::string& path, const Problem& P, const std::vector<TracerHistory>& h) {
  if (P.tracers.empty()) return;
  H5Out f(path);
  for (size_t i = 0; i < P.tracers.size(); ++i) {
    const Tracer& T = P.tracers[i];
    const TracerHistory& H = h[i];
    const std::string g = T.name;
    const size_t np = T.index.size(), nt = H.t.size();
    f.group(g);
    f.text(g + "/field", T.field);
    f.text(g + "/units", *tracer_units(T.field_id) ? tracer_units(T.field_id) : "-");
    f.text(g + "/kind", T.node ? "node" : "zone");
    f.text(g + "/about", "value[sample][point] of the field at points that move with the material; x, y: where each is "
                         "(its zone's centroid, or its node); x0, y0: where the deck placed it; t in us, lengths in cm");
    f.ints(g + "/index", T.index);
    f.reals(g + "/x0", T.x0);
    f.reals(g + "/y0", T.y0);
    f.reals(g + "/t", H.t);
    f.reals(g + "/value", H.value.data(), nt, np);
    f.reals(g + "/x", H.x.data(), nt, np);
    f.reals(g + "/y", H.y.data(), nt, np);
  }
  f.commit();
}

}  // namespace crush

#include "sim/io/VtkWriter.h"

#include <iomanip>

namespace sccmix::sim {

void writeVtp(std::ostream& os, const Particles& P) {
  const std::size_t n = P.size();
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "<PolyData>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
     << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  os << std::setprecision(7);
  os << "<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
  os << "<DataArray type=\"Float32\" Name=\"velocity\" NumberOfComponents=\"3\" "
        "format=\"ascii\">\n";
  for (const Vec3& v : P.v) os << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  os << "</DataArray>\n<DataArray type=\"Float32\" Name=\"pressure\" format=\"ascii\">\n";
  for (double p : P.p) os << p << '\n';
  os << "</DataArray>\n<DataArray type=\"Float32\" Name=\"effective_viscosity\" "
        "format=\"ascii\">\n";
  for (double e : P.eta) os << e << '\n';
  os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"tag\" format=\"ascii\">\n";
  for (int t : P.tag) os << t << '\n';
  os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"surface\" format=\"ascii\">\n";
  for (auto s : P.surface) os << static_cast<int>(s) << '\n';
  os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"id\" format=\"ascii\">\n";
  for (int t : P.id) os << t << '\n';
  os << "</DataArray>\n</PointData>\n";
  os << "<Points>\n<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& x : P.x) os << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  os << "</DataArray>\n</Points>\n";
  os << "<Verts>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) os << i << '\n';
  os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) os << i + 1 << '\n';
  os << "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

void writePvd(std::ostream& os, const std::vector<std::pair<double, std::string>>& frames) {
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
        "byte_order=\"LittleEndian\">\n<Collection>\n";
  os << std::setprecision(9);
  for (const auto& f : frames)
    os << "  <DataSet timestep=\"" << f.first << "\" group=\"\" part=\"0\" file=\"" << f.second
       << "\"/>\n";
  os << "</Collection>\n</VTKFile>\n";
}

}  // namespace sccmix::sim

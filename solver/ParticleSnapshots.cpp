#include "solver/ParticleSnapshots.hpp"

#include <hdf5.h>

#include <fstream>
#include <stdexcept>

namespace slosh::sph {
namespace {

void write_dataset(hid_t group, const char* name, const std::vector<double>& v, hsize_t rows, hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
  const hid_t ds = H5Dcreate2(group, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = ds < 0 ? -1 : H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(space);
  if (st < 0) throw std::runtime_error(std::string("particle snapshots: cannot write dataset ") + name);
}

std::string file_part(const std::string& path) {
  const std::size_t s = path.find_last_of('/');
  return s == std::string::npos ? path : path.substr(s + 1);
}

}  // namespace

ParticleSnapshots::ParticleSnapshots(std::string base) : base_(std::move(base)), h5_name_(base_ + ".h5") {
  file_ = H5Fcreate(h5_name_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("particle snapshots: cannot create '" + h5_name_ + "'");
  write_xdmf();
}

ParticleSnapshots::~ParticleSnapshots() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

void ParticleSnapshots::write(const SphSystem& s) {
  const ParticleArrays& f = s.fluid();
  const std::size_t n = f.size();
  const std::string name = "step_" + std::to_string(times_.size());
  const hid_t g = H5Gcreate2(static_cast<hid_t>(file_), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw std::runtime_error("particle snapshots: cannot create group " + name + " in " + h5_name_);
  buf_.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) buf_[3 * i] = 0.0, buf_[3 * i + 1] = f.y[i], buf_[3 * i + 2] = f.z[i];
  write_dataset(g, "position", buf_, n, 3);
  for (std::size_t i = 0; i < n; ++i) buf_[3 * i] = 0.0, buf_[3 * i + 1] = f.vy[i], buf_[3 * i + 2] = f.vz[i];
  write_dataset(g, "velocity", buf_, n, 3);
  write_dataset(g, "density", f.rho, n, 1);
  write_dataset(g, "pressure", s.pressure(), n, 1);
  H5Gclose(g);
  H5Fflush(static_cast<hid_t>(file_), H5F_SCOPE_GLOBAL);
  times_.push_back(s.time());
  sizes_.push_back(n);
  write_xdmf();
}

void ParticleSnapshots::write_xdmf() const {
  const std::string xmf = base_ + ".xmf", h5 = file_part(h5_name_);
  std::ofstream o(xmf);
  if (!o) throw std::runtime_error("particle snapshots: cannot write '" + xmf + "'");
  o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const std::size_t n = sizes_[k];
    const std::string p = h5 + ":/step_" + std::to_string(k) + "/";
    o << "   <Grid Name=\"step_" << k << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << times_[k] << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
      << "    <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << n
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << p << "position</DataItem></Geometry>\n"
      << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\"><DataItem Dimensions=\"" << n
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << p << "velocity</DataItem></Attribute>\n";
    for (const char* a : {"density", "pressure"})
      o << "    <Attribute Name=\"" << a << "\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\"" << n
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << p << a << "</DataItem></Attribute>\n";
    o << "   </Grid>\n";
  }
  o << "  </Grid>\n </Domain>\n</Xdmf>\n";
}

}  // namespace slosh::sph

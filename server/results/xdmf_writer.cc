#include "server/results/xdmf_writer.h"

#include <cstdio>
#include <sstream>

#include "server/results/atomic_file.h"

namespace slopesph::results {
namespace {

struct DataType {
  const char* number_type;
  int precision;
};
constexpr DataType kFloat64{"Float", 8};
constexpr DataType kUInt8{"UChar", 1};
constexpr DataType kInt32{"Int", 4};

// The time as text that reads back to the same double.
std::string exact(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// File names are the one free text in the document.
std::string xml_escaped(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string dims(std::size_t rows, std::size_t columns) {
  return columns > 0 ? std::to_string(rows) + " " + std::to_string(columns) : std::to_string(rows);
}

class GridWriter {
 public:
  GridWriter(std::ostream& out, std::string h5, std::size_t n)
      : out_(out), h5_(xml_escaped(h5)), n_(n) {}

  void data_item(const std::string& path, std::size_t columns, DataType type, const char* indent) {
    out_ << indent << "<DataItem Format=\"HDF\" NumberType=\"" << type.number_type
         << "\" Precision=\"" << type.precision << "\" Dimensions=\"" << dims(n_, columns) << "\">"
         << h5_ << ":" << path << "</DataItem>\n";
  }

  void attribute(const std::string& name, const char* type, const std::string& path,
                 std::size_t columns, DataType data) {
    out_ << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << type
         << "\" Center=\"Node\">\n";
    data_item(path, columns, data, "          ");
    out_ << "        </Attribute>\n";
  }

  void frame(const FrameRecord& frame) {
    const std::string& f = frame.group;
    out_ << "      <Grid Name=\"frame_" << f.substr(f.rfind('/') + 1)
         << "\" GridType=\"Uniform\">\n"
         << "        <Time Value=\"" << exact(frame.time) << "\"/>\n"
         << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n_
         << "\" NodesPerElement=\"1\">\n";
    data_item("/particles/vertex_index", 0, kInt32, "          ");
    out_ << "        </Topology>\n"
         << "        <Geometry GeometryType=\"XY\">\n";
    data_item(f + "/position", 2, kFloat64, "          ");
    out_ << "        </Geometry>\n";
    attribute("velocity", "Vector", f + "/velocity_xyz", 3, kFloat64);
    attribute("displacement", "Vector", f + "/displacement_xyz", 3, kFloat64);
    for (const char* component : {"stress_xx", "stress_yy", "stress_zz", "stress_xy"}) {
      attribute(component, "Scalar", f + "/" + component, 0, kFloat64);
    }
    attribute("plastic_strain", "Scalar", f + "/plastic_strain", 0, kFloat64);
    attribute("failed", "Scalar", f + "/failed", 0, kUInt8);
    attribute("pore_pressure", "Scalar", f + "/pore_pressure", 0, kFloat64);
    attribute("kind", "Scalar", "/particles/kind", 0, kUInt8);
    attribute("material", "Scalar", "/particles/material", 0, kInt32);
    out_ << "      </Grid>\n";
  }

 private:
  std::ostream& out_;
  std::string h5_;
  std::size_t n_;
};

}  // namespace

std::string xdmf_document(const std::string& hdf5_file_name, std::size_t particle_count,
                          const std::vector<FrameRecord>& frames) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"3.0\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  GridWriter grid(out, hdf5_file_name, particle_count);
  for (const FrameRecord& frame : frames) grid.frame(frame);
  out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return out.str();
}

void write_xdmf(const std::filesystem::path& xdmf_path, const std::string& hdf5_file_name,
                std::size_t particle_count, const std::vector<FrameRecord>& frames) {
  write_text_file_atomically(xdmf_path, xdmf_document(hdf5_file_name, particle_count, frames));
}

}  // namespace slopesph::results

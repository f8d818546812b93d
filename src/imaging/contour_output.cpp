#include "vakhum/imaging/contour_output.h"
#include "vakhum/io/xml_text.h"


#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"

namespace vakhum {
namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void write_contours_svg(const std::filesystem::path& path, const SliceImage& image,
                        const std::vector<SliceContour>& contours, const std::string& background) {
  const std::string w = std::to_string(image.width), h = std::to_string(image.height);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
                    "xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" + w + "\" height=\"" + h +
                    "\" viewBox=\"-0.5 -0.5 " + w + " " + h + "\">\n";
  out += "<!-- vakhum ct slice: pixel (column,row) is at CT-frame origin + column*pixel*u + row*pixel*v; pixel " +
         format_shortest(image.pixel) + " mm -->\n";
  if (!background.empty()) {
    out += "<image x=\"-0.5\" y=\"-0.5\" width=\"" + w + "\" height=\"" + h + "\" xlink:href=\"" +
           xml_escaped(background) + "\"/>\n";
  }
  std::string current;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    const SliceContour& c = contours[i];
    if (i == 0 || c.mesh != current) {
      if (i != 0) out += "</g>\n";
      current = c.mesh;
      out += "<g fill=\"none\" stroke=\"" + hex_colour(c.colour) + "\" stroke-width=\"1\"><title>" +
             xml_escaped(c.mesh) + "</title>\n";
    }
    out += c.contour.closed ? "<polygon points=\"" : "<polyline points=\"";
    for (std::size_t p = 0; p < c.pixels.size(); ++p) {
      if (p) out += ' ';
      append_fixed(out, c.pixels[p].x(), 3);
      out += ',';
      append_fixed(out, c.pixels[p].y(), 3);
    }
    out += "\"/>\n";
  }
  if (!contours.empty()) out += "</g>\n";
  out += "</svg>\n";
  write_file_atomically(path, out);
}

void write_contours_csv(const std::filesystem::path& path, const std::vector<SliceContour>& contours) {
  std::string out = "mesh,contour,closed,point,x,y,z,column,row\n";
  for (std::size_t i = 0; i < contours.size(); ++i) {
    const SliceContour& c = contours[i];
    for (std::size_t p = 0; p < c.pixels.size(); ++p) {
      out += csv_field(c.mesh) + ',' + std::to_string(i + 1) + ',' + (c.contour.closed ? "1" : "0") + ',' +
             std::to_string(p + 1);
      for (const double value : {c.contour.points[p].x(), c.contour.points[p].y(), c.contour.points[p].z()}) {
        out += ',';
        append_fixed(out, value, 6);
      }
      out += ',';
      append_fixed(out, c.pixels[p].x(), 3);
      out += ',';
      append_fixed(out, c.pixels[p].y(), 3);
      out += '\n';
    }
  }
  write_file_atomically(path, out);
}

}  // namespace vakhum

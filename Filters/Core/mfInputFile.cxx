#include "mfInputFile.h"

#include "mfError.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace mf {
namespace {
std::string lowerCase(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string extensionOf(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return "";
  }
  return lowerCase(path.substr(dot));
}

std::string bytesText(double bytes)
{
  std::ostringstream s;
  s.precision(3);
  if (bytes >= 1024.0 * 1024.0 * 1024.0) {
    s << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
  } else if (bytes >= 1024.0 * 1024.0) {
    s << bytes / (1024.0 * 1024.0) << " MiB";
  } else {
    s << std::llround(bytes) << " bytes";
  }
  return s.str();
}

std::string countText(double n)
{
  std::ostringstream s;
  s.precision(15);
  s << n;
  return s.str();
}

// The first bytes of the file, for "it starts with ..." messages.
std::string head(const std::string& path, std::size_t n = 32)
{
  std::ifstream in(path, std::ios::binary);
  std::string bytes(n, '\0');
  in.read(&bytes[0], static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return bytes;
}

// A count as a file declares it: a non-negative integer, as a double (so that 10^30 does not
// overflow). Returns false where the token is no number at all (the reader will say so).
bool parseCount(const std::string& token, double& value)
{
  if (token.empty()) {
    return false;
  }
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0';
}

// The sizes declared so far in one file, against what the file and the memory can hold.
class Budget
{
public:
  Budget(const std::string& path, double fileSize, double memoryLimit)
    : Path(path), FileSize(fileSize), MemoryLimit(memoryLimit)
  {
  }

  // A declared count must be an integer >= 0.
  double count(const std::string& token, const std::string& what) const
  {
    double n = 0.0;
    if (!parseCount(token, n)) {
      return -1.0; // undecidable: not a number
    }
    if (!(n >= 0.0) || n != std::floor(n) || !std::isfinite(n)) {
      throw InputError("'" + Path + "' declares an invalid " + what + " '" + printable(token, 40) +
                       "'");
    }
    return n;
  }

  // `what` needs at least fileBytes of data in the file and memoryBytes of arrays in memory (the
  // latter adds up over the whole file).
  void require(const std::string& what, double fileBytes, double memoryBytes)
  {
    if (fileBytes > this->FileSize) {
      throw InputError("'" + Path + "' declares " + what + ", which needs at least " +
                       bytesText(fileBytes) + " of data, but the file is only " +
                       bytesText(this->FileSize) + " long (truncated or corrupt)");
    }
    this->Memory += memoryBytes;
    this->limit(what, this->Memory);
  }

  // A count of points or cells that anything downstream must hold (8 bytes each at least).
  void elements(const std::string& what, double n) { this->limit(what, 8.0 * n); }

  double fileSize() const { return this->FileSize; }
  const std::string& path() const { return this->Path; }

private:
  void limit(const std::string& what, double bytes) const
  {
    if (bytes > this->MemoryLimit) {
      throw InputError("'" + Path + "' declares " + what + ", about " + bytesText(bytes) +
                       " in memory, more than the readers' limit of " +
                       bytesText(this->MemoryLimit) +
                       " (3/4 of the physical memory); the file is corrupt or too large for this "
                       "machine");
    }
  }

  std::string Path;
  double FileSize;
  double MemoryLimit;
  double Memory = 0.0;
};

// Bytes of one value of a type named in a file, `unknown` for a name not in the table.
double sizeOf(const std::map<std::string, double>& sizes, const std::string& type, double unknown)
{
  const auto it = sizes.find(type);
  return it == sizes.end() ? unknown : it->second;
}

// ---- VTK XML ------------------------------------------------------------------------------------
double xmlTypeSize(const std::string& type)
{
  static const std::map<std::string, double> sizes = {
    // clang-format off
    {"Int8", 1}, {"UInt8", 1}, {"Char", 1}, {"Int16", 2}, {"UInt16", 2}, {"Int32", 4},
    {"UInt32", 4}, {"Float32", 4}, {"Int64", 8}, {"UInt64", 8}, {"Float64", 8}, {"IdType", 8},
    {"String", 1}, {"Bit", 0.125},
    // clang-format on
  };
  return sizeOf(sizes, type, 1.0);
}

// Name and attributes of a tag's text (between '<' and '>').
struct Tag
{
  std::string name;
  std::map<std::string, std::string> attributes;
  bool closing = false;
  bool selfClosing = false;

  std::string get(const std::string& key) const
  {
    const auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
};

Tag parseTag(const std::string& text)
{
  Tag tag;
  std::size_t i = 0;
  if (!text.empty() && text[0] == '/') {
    tag.closing = true;
    i = 1;
  }
  tag.selfClosing = !text.empty() && text.back() == '/';
  while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '/') {
    tag.name.push_back(text[i++]);
  }
  while (i < text.size()) {
    while (i < text.size() && (std::isspace(static_cast<unsigned char>(text[i])) || text[i] == '/'))
      ++i;
    std::string key;
    while (i < text.size() && text[i] != '=' && !std::isspace(static_cast<unsigned char>(text[i])))
      key.push_back(text[i++]);
    while (i < text.size() && text[i] != '"' && text[i] != '\'')
      ++i;
    if (i >= text.size()) {
      break;
    }
    const char quote = text[i++];
    const std::size_t close = text.find(quote, i);
    if (close == std::string::npos) {
      break;
    }
    tag.attributes[key] = text.substr(i, close - i);
    i = close + 1;
  }
  return tag;
}

// Point and cell counts of an extent "x0 x1 y0 y1 z0 z1"; false where it does not parse.
bool extentCounts(const std::string& text, double& points, double& cells)
{
  std::istringstream in(text);
  double e[6];
  for (double& v : e) {
    if (!(in >> v)) {
      return false;
    }
  }
  points = 1.0;
  cells = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double n = e[2 * a + 1] - e[2 * a] + 1.0;
    if (!(n >= 1.0)) {
      return false; // an empty extent: the reader reads nothing
    }
    points *= n;
    cells *= std::max(1.0, n - 1.0);
  }
  return true;
}

void checkXML(const std::string& path, Budget& budget)
{
  const std::string start = head(path, 64);
  std::size_t first = start.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (first < start.size() && std::isspace(static_cast<unsigned char>(start[first])))
    ++first;
  if (first >= start.size() || start[first] != '<') {
    throw InputError("'" + path + "' is not a VTK XML file (it starts with '" +
                     printable(start, 32) + "')");
  }
  std::ifstream in(path, std::ios::binary);
  // Data sizes: the file holds raw or base64 bytes, at least the array's size, unless compressed
  // (DEFLATE expands at most 1032:1, LZ4 255:1; LZMA has no useful bound).
  double compression = 1.0;
  std::map<std::string, double> counts; // of the current piece: Points, Cells, Polys, ...
  std::vector<std::string> sections;
  while (in.ignore(std::numeric_limits<std::streamsize>::max(), '<')) {
    std::string text;
    if (!std::getline(in, text, '>')) {
      break;
    }
    if (text.empty() || text[0] == '?' || text[0] == '!') {
      continue;
    }
    const Tag tag = parseTag(text);
    if (tag.closing) {
      if (!sections.empty() && sections.back() == tag.name) {
        sections.pop_back();
      }
      continue;
    }
    if (tag.name == "AppendedData") {
      break; // raw bytes follow; every declaration came before
    }
    if (tag.name == "VTKFile") {
      const std::string compressor = tag.get("compressor");
      if (!compressor.empty()) {
        compression = compressor.find("LZMA") != std::string::npos ? 0.0 : 1.0 / 1100.0;
      }
    } else if (tag.name == "Piece" || tag.name == "ImageData" || tag.name == "RectilinearGrid" ||
               tag.name == "StructuredGrid") {
      double points = 0.0, cells = 0.0;
      const std::string extent = tag.get(tag.name == "Piece" ? "Extent" : "WholeExtent");
      if (!extent.empty() && extentCounts(extent, points, cells)) {
        budget.elements("the extent " + extent + " (" + countText(points) + " points)", points);
        counts = {{"Points", points}, {"Cells", cells}};
      } else if (tag.name == "Piece") {
        counts.clear();
        for (const char* key : {"Points", "Cells", "Verts", "Lines", "Strips", "Polys"}) {
          const std::string attribute = std::string("NumberOf") + key;
          const double n = budget.count(tag.get(attribute), attribute);
          if (n >= 0.0) {
            budget.elements(attribute + "=\"" + tag.get(attribute) + "\"", n);
            counts[key] = n;
          }
        }
        if (!counts.count("Cells")) {
          counts["Cells"] = counts["Verts"] + counts["Lines"] + counts["Strips"] + counts["Polys"];
        }
      }
    } else if (tag.name == "DataArray" || tag.name == "Array") {
      const std::string section = sections.empty() ? std::string() : sections.back();
      double tuples = budget.count(tag.get("NumberOfTuples"), "NumberOfTuples");
      const std::string name = tag.get("Name");
      if (tuples < 0.0) {
        // The section says how many: points, cells, or the cells of one kind of a polydata. A
        // cell may have no points, so connectivity gets no lower bound.
        const std::string of = section == "Points" || section == "PointData" ? "Points"
                               : section == "CellData" || section == "Cells" ? "Cells"
                                                                             : section;
        const auto it = counts.find(of);
        tuples = it == counts.end() || name == "connectivity" ? 0.0 : it->second;
      }
      double components = budget.count(tag.get("NumberOfComponents"), "NumberOfComponents");
      components = components < 0.0 ? 1.0 : std::max(components, 1.0);
      const double bytes = tuples * components * xmlTypeSize(tag.get("type"));
      const double inFile =
        tag.get("format") == "ascii" ? tuples * components : bytes * compression;
      budget.require("the " + (section.empty() ? std::string("data") : section) + " array '" +
                       printable(name, 40) + "' of " + countText(tuples) + " tuples of " +
                       countText(components) + " components",
                     inFile,
                     bytes);
    }
    if (!tag.selfClosing) {
      sections.push_back(tag.name);
    }
  }
}

// ---- legacy VTK ---------------------------------------------------------------------------------
// Bytes of one binary value of a legacy type; 0 where it is unknown or variable (vtkIdType is
// written as 4 or 8 bytes depending on the version, strings have no fixed size).
double legacyTypeSize(const std::string& type)
{
  static const std::map<std::string, double> sizes = {
    // clang-format off
    {"unsigned_char", 1}, {"char", 1}, {"short", 2}, {"unsigned_short", 2}, {"int", 4},
    {"unsigned_int", 4}, {"float", 4}, {"double", 8}, {"vtktypeint64", 8}, {"vtktypeuint64", 8},
    {"vtktypeint32", 4}, {"vtktypeuint32", 4}, {"vtktypeint8", 1}, {"vtktypeuint8", 1},
    {"vtktypeint16", 2}, {"vtktypeuint16", 2}, {"vtktypefloat32", 4}, {"vtktypefloat64", 8},
    // clang-format on
  };
  return sizeOf(sizes, lowerCase(type), 0.0);
}

bool isLegacyType(const std::string& type)
{
  const std::string t = lowerCase(type);
  return legacyTypeSize(t) > 0.0 || t == "bit" || t == "vtkidtype" || t == "long" ||
         t == "unsigned_long" || t == "string" || t == "utf8_string" || t == "variant";
}

class LegacyScanner
{
public:
  // modern: a version 5 file (OFFSETS and CONNECTIVITY sections after CELLS).
  LegacyScanner(std::ifstream& in, Budget& budget, bool binary, bool modern)
    : In(in), B(budget), Binary(binary), Modern(modern)
  {
  }

  // Scans the declarations line by line; in a binary file it skips each payload by its exact
  // size, and stops at anything it does not know (it cannot find the next line reliably).
  void run()
  {
    std::string line;
    while (std::getline(this->In, line)) {
      std::istringstream tokens(line);
      std::vector<std::string> t;
      std::string token;
      while (t.size() < 8 && tokens >> token) {
        t.push_back(token);
      }
      // Numbers (ASCII data) declare nothing.
      if (t.empty() || std::isdigit(static_cast<unsigned char>(t[0][0])) || t[0][0] == '-' ||
          t[0][0] == '+' || t[0][0] == '.') {
        continue;
      }
      if (!this->declaration(t) && this->Binary) {
        return;
      }
    }
  }

private:
  // `values` values of `type` follow (a binary payload when the file is binary).
  bool payload(const std::string& what, double values, const std::string& type)
  {
    if (values < 0.0) {
      return false;
    }
    const double size = legacyTypeSize(type);
    const double perValue = this->Binary ? size : 1.0; // ASCII: a digit at least
    this->B.require(what, values * perValue, values * std::max(size, 1.0));
    if (!this->Binary) {
      return true;
    }
    if (size == 0.0) {
      return false;
    }
    const double position = static_cast<double>(this->In.tellg());
    if (position + values * size > this->B.fileSize()) {
      throw InputError("'" + this->B.path() + "' declares " + what + " at byte " +
                       countText(position) + ", but the file ends after " +
                       bytesText(this->B.fileSize()) + " (truncated)");
    }
    this->In.seekg(static_cast<std::streamoff>(values * size), std::ios::cur);
    return static_cast<bool>(this->In);
  }

  double count(const std::vector<std::string>& t, std::size_t i, const char* what) const
  {
    return i < t.size() ? this->B.count(t[i], what) : -1.0;
  }

  bool declaration(const std::vector<std::string>& t)
  {
    const std::string key = t[0];
    const std::size_t n = t.size();
    // METADATA blocks (INFORMATION, NAME, DATA lines) carry no payload.
    if (key == "DATASET" || key == "ORIGIN" || key == "SPACING" || key == "ASPECT_RATIO" ||
        key == "METADATA" || key == "INFORMATION" || key == "NAME" || key == "DATA") {
      return true;
    }
    if (key == "POINTS" && n >= 3) {
      const double points = this->count(t, 1, "number of points");
      this->B.elements("POINTS " + t[1], points);
      return this->payload("POINTS " + t[1] + " " + t[2], 3.0 * points, t[2]);
    }
    if ((key == "CELLS" || key == "POLYGONS" || key == "VERTICES" || key == "LINES" ||
         key == "TRIANGLE_STRIPS") &&
        n >= 3) {
      const double cells = this->count(t, 1, "number of cells");
      const double size = this->count(t, 2, "cell list size");
      this->B.elements(key + " " + t[1], cells);
      if (cells < 0.0 || size < 0.0) {
        return false;
      }
      const std::string what = key + " " + t[1] + " " + t[2];
      if (!this->Modern) {
        return this->payload(what, size, "int");
      }
      // Version 5: offsets and connectivity follow in their own sections (skipped there).
      this->Offsets = cells;
      this->Connectivity = size;
      this->B.require(what, this->Binary ? 0.0 : cells + size, 8.0 * (cells + size));
      return true;
    }
    if ((key == "OFFSETS" || key == "CONNECTIVITY") && n >= 2) {
      // Bounded by CELLS above (checked there), skipped here.
      const double values = key == "OFFSETS" ? this->Offsets : this->Connectivity;
      if (!this->Binary) {
        return true;
      }
      const double size = legacyTypeSize(t[1]);
      if (size == 0.0 || values < 0.0) {
        return false;
      }
      const double position = static_cast<double>(this->In.tellg());
      if (position + values * size > this->B.fileSize()) {
        throw InputError("'" + this->B.path() + "' declares " + key + " of " + countText(values) +
                         " values, but the file ends first (truncated)");
      }
      this->In.seekg(static_cast<std::streamoff>(values * size), std::ios::cur);
      return static_cast<bool>(this->In);
    }
    if (key == "CELL_TYPES" && n >= 2) {
      const double cells = this->count(t, 1, "number of cell types");
      this->B.elements("CELL_TYPES " + t[1], cells);
      return this->payload("CELL_TYPES " + t[1], cells, "int");
    }
    if ((key == "POINT_DATA" || key == "CELL_DATA") && n >= 2) {
      this->Tuples = this->count(t, 1, "number of tuples");
      this->B.elements(key + " " + t[1], this->Tuples);
      return this->Tuples >= 0.0;
    }
    if (key == "DIMENSIONS" && n >= 4) {
      double points = 1.0;
      for (std::size_t i = 1; i <= 3; ++i) {
        points *= std::max(0.0, this->count(t, i, "dimension"));
      }
      this->B.elements("DIMENSIONS " + t[1] + " " + t[2] + " " + t[3], points);
      return true;
    }
    if ((key == "X_COORDINATES" || key == "Y_COORDINATES" || key == "Z_COORDINATES") && n >= 3) {
      return this->payload(key + " " + t[1], this->count(t, 1, "number of coordinates"), t[2]);
    }
    if (key == "SCALARS" && n >= 3) {
      // SCALARS name type [components], then a LOOKUP_TABLE line, then the values.
      const double components = n >= 4 ? this->count(t, 3, "number of components") : 1.0;
      this->Pending = this->Tuples * components;
      this->PendingType = t[2];
      this->PendingWhat = "SCALARS " + t[1];
      return true;
    }
    if (key == "LOOKUP_TABLE" && n >= 2) {
      if (this->Pending >= 0.0) {
        const double values = this->Pending;
        this->Pending = -1.0;
        return this->payload(this->PendingWhat, values, this->PendingType);
      }
      const double size = this->count(t, 2, "lookup table size");
      return this->payload(
        "LOOKUP_TABLE " + t[1], 4.0 * size, this->Binary ? "unsigned_char" : "float");
    }
    const int width = key == "VECTORS" || key == "NORMALS" ? 3 : key == "TENSORS" ? 9 : 0;
    if (width > 0 && n >= 3) {
      return this->payload(key + " " + t[1], this->Tuples * width, t[2]);
    }
    if (key == "TEXTURE_COORDINATES" && n >= 4) {
      return this->payload(key + " " + t[1], this->Tuples * this->count(t, 2, "dimension"), t[3]);
    }
    if (key == "FIELD" && n >= 3) {
      this->FieldArrays = this->count(t, 2, "number of arrays");
      return this->FieldArrays >= 0.0;
    }
    if (this->FieldArrays > 0.0 && n == 4 && isLegacyType(t[3])) {
      // name components tuples type
      this->FieldArrays -= 1.0;
      const double components = this->count(t, 1, "number of components");
      const double tuples = this->count(t, 2, "number of tuples");
      if (components < 0.0 || tuples < 0.0) {
        return false;
      }
      return this->payload(
        "the field array '" + printable(t[0], 40) + "'", components * tuples, t[3]);
    }
    return false;
  }

  std::ifstream& In;
  Budget& B;
  bool Binary;
  bool Modern;
  double Tuples = 0.0;
  double Offsets = -1.0;
  double Connectivity = -1.0;
  double FieldArrays = 0.0;
  double Pending = -1.0;
  std::string PendingType;
  std::string PendingWhat;
};

void checkLegacy(const std::string& path, Budget& budget)
{
  std::ifstream in(path, std::ios::binary);
  std::string version, title, format;
  std::getline(in, version);
  if (version.compare(0, 22, "# vtk DataFile Version") != 0) {
    throw InputError("'" + path + "' is not a legacy VTK file (it starts with '" +
                     printable(head(path), 32) + "', not '# vtk DataFile Version')");
  }
  std::getline(in, title);
  std::getline(in, format);
  while (!format.empty() && std::isspace(static_cast<unsigned char>(format.back())))
    format.pop_back();
  const std::string f = lowerCase(format);
  if (f != "ascii" && f != "binary") {
    return; // the reader names the bad format line
  }
  LegacyScanner scanner(in, budget, f == "binary", std::atof(version.c_str() + 22) >= 5.0);
  scanner.run();
}

// ---- PLY, STL ----------------------------------------------------------------------------------
double plyTypeSize(const std::string& type)
{
  static const std::map<std::string, double> sizes = {
    // clang-format off
    {"char", 1}, {"uchar", 1}, {"int8", 1}, {"uint8", 1}, {"short", 2}, {"ushort", 2},
    {"int16", 2}, {"uint16", 2}, {"int", 4}, {"uint", 4}, {"int32", 4}, {"uint32", 4},
    {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8},
    // clang-format on
  };
  return sizeOf(sizes, type, 1.0);
}

struct PlyProperty
{
  double size = 0.0;     ///< a fixed property's bytes; a list's count bytes
  double itemSize = 0.0; ///< a list's item bytes; 0 for a fixed property
};

struct PlyElement
{
  std::string what;
  double count = 0.0;
  std::vector<PlyProperty> properties;
};

// Walks the binary data of a PLY file element by element (reading only the list counts), so
// that a truncated file is refused before vtkPLY reads past its end (it crashed there).
void walkBinaryPLY(std::ifstream& in,
                   const std::vector<PlyElement>& elements,
                   bool bigEndian,
                   const Budget& budget)
{
  for (const PlyElement& e : elements) {
    for (double i = 0; i < e.count; i += 1.0) {
      double skip = 0.0;
      for (const PlyProperty& p : e.properties) {
        if (p.itemSize == 0.0) {
          skip += p.size;
          continue;
        }
        in.seekg(static_cast<std::streamoff>(skip), std::ios::cur);
        skip = 0.0;
        unsigned char bytes[8] = {0, 0, 0, 0, 0, 0, 0, 0};
        const int n = static_cast<int>(p.size);
        if (n < 1 || n > 4 || !in.read(reinterpret_cast<char*>(bytes), n)) {
          throw InputError("'" + budget.path() + "' ends inside " + e.what + " (truncated)");
        }
        std::uint32_t items = 0;
        for (int k = 0; k < n; ++k) {
          items |= std::uint32_t(bytes[bigEndian ? n - 1 - k : k]) << (8 * k);
        }
        skip += items * p.itemSize;
      }
      // Fixed-size elements are skipped all at once.
      if (i == 0.0 && std::all_of(e.properties.begin(),
                                  e.properties.end(),
                                  [](const PlyProperty& p) { return p.itemSize == 0.0; })) {
        skip *= e.count;
        i = e.count;
      }
      in.seekg(static_cast<std::streamoff>(skip), std::ios::cur);
      if (!in || static_cast<double>(in.tellg()) > budget.fileSize()) {
        throw InputError("'" + budget.path() + "' ends inside " + e.what + " (truncated)");
      }
    }
  }
}

// The same for ASCII data: one line per element, with a value per fixed property and a count
// and that many items per list (vtkPLY asserted on a short file).
void walkAsciiPLY(std::ifstream& in, const std::vector<PlyElement>& elements, const Budget& budget)
{
  std::string line;
  for (const PlyElement& e : elements) {
    for (double i = 0; i < e.count; i += 1.0) {
      if (!std::getline(in, line)) {
        throw InputError("'" + budget.path() + "' ends after " + countText(i) + " of its " +
                         e.what + " (truncated)");
      }
      std::istringstream tokens(line);
      for (const PlyProperty& p : e.properties) {
        double value = 0.0;
        bool ok = static_cast<bool>(tokens >> value);
        for (double k = 0; ok && p.itemSize != 0.0 && k < value; k += 1.0) {
          double item;
          ok = static_cast<bool>(tokens >> item);
        }
        if (!ok) {
          throw InputError("'" + budget.path() + "': item " + countText(i) + " of " + e.what +
                           " has too few values ('" + printable(line, 60) + "')");
        }
      }
    }
  }
}

void checkPLY(const std::string& path, Budget& budget)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::getline(in, line);
  if (line.compare(0, 3, "ply") != 0) {
    throw InputError("'" + path + "' is not a PLY file (it starts with '" +
                     printable(head(path), 32) + "')");
  }
  std::string format;
  std::vector<PlyElement> elements;
  while (std::getline(in, line) && line.compare(0, 10, "end_header") != 0) {
    std::istringstream tokens(line);
    std::string key, a, b, c;
    tokens >> key >> a >> b >> c;
    if (key == "format") {
      format = a;
    } else if (key == "element") {
      const double n = budget.count(b, "element count");
      if (n < 0.0) {
        return;
      }
      elements.push_back({"element " + printable(a, 40) + " " + b, n, {}});
      budget.elements(elements.back().what, n);
    } else if (key == "property" && !elements.empty()) {
      // "property list COUNT_TYPE ITEM_TYPE name" or "property TYPE name"
      elements.back().properties.push_back(a == "list" ? PlyProperty{plyTypeSize(b), plyTypeSize(c)}
                                                       : PlyProperty{plyTypeSize(a), 0});
    }
  }
  if (!in) {
    return; // no end_header: the reader says so
  }
  const bool binary = format.compare(0, 6, "binary") == 0;
  // At least: a character per property (ASCII), the fixed bytes and list counts (binary).
  double need = static_cast<double>(in.tellg());
  for (const PlyElement& e : elements) {
    double bytes = 0.0;
    for (const PlyProperty& p : e.properties) {
      bytes += binary ? p.size : 1.0;
    }
    need += e.count * bytes;
    budget.require(e.what, need, e.count * std::max(bytes, 1.0));
  }
  if (binary) {
    walkBinaryPLY(in, elements, format == "binary_big_endian", budget);
  } else if (format == "ascii") {
    walkAsciiPLY(in, elements, budget);
  }
}

// VTK's rule (vtksys DetectFileType): binary if 5 % or more of the first 256 bytes are not text.
bool looksBinary(const std::string& start)
{
  std::size_t text = 0;
  for (unsigned char c : start) {
    text += std::isprint(c) || c == '\n' || c == '\r' || c == '\t';
  }
  return !start.empty() && static_cast<double>(start.size() - text) >= 0.05 * start.size();
}

// Formats that are text only (OBJ, OFF, ASCII Medit): binary data is not one of them.
void checkText(const std::string& path, const std::string& ext)
{
  const std::string start = head(path, 256);
  if (looksBinary(start)) {
    throw InputError("'" + path + "' holds binary data, but " + ext +
                     " is a text format (the file starts with '" + printable(start, 32) + "')");
  }
}

void checkSTL(const std::string& path, Budget& budget)
{
  const std::string start = head(path, 256);
  if (!looksBinary(start)) {
    return; // ASCII: no declared sizes
  }
  if (budget.fileSize() < 84.0) {
    throw InputError("'" + path +
                     "' is not an STL file (binary, but shorter than the 84-byte "
                     "header of a binary STL)");
  }
  const unsigned char* h = reinterpret_cast<const unsigned char*>(start.data());
  const double triangles =
    static_cast<double>(h[80] | (h[81] << 8) | (h[82] << 16) | (std::uint32_t(h[83]) << 24));
  budget.require(
    countText(triangles) + " triangles (binary STL)", 84.0 + 50.0 * triangles, 36.0 * triangles);
}
} // namespace

std::string printable(const std::string& text, std::size_t maxLength)
{
  std::string out;
  for (unsigned char c : text) {
    if (out.size() >= maxLength) {
      out += "...";
      break;
    }
    if ((c >= 32 && c < 127) || c == '\n' || c == '\t') {
      out.push_back(static_cast<char>(c));
    } else {
      static const char* digits = "0123456789abcdef";
      out += "\\x";
      out.push_back(digits[c >> 4]);
      out.push_back(digits[c & 15]);
    }
  }
  return out;
}

double defaultMemoryLimit()
{
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) {
    return 4.0 * 1024.0 * 1024.0 * 1024.0;
  }
  return 0.75 * static_cast<double>(pages) * static_cast<double>(pageSize);
}

void requireRegularFile(const std::string& path)
{
  struct stat info;
  if (::stat(path.c_str(), &info) != 0) {
    throw InputError("cannot open '" + path + "'");
  }
  if (S_ISDIR(info.st_mode)) {
    throw InputError("'" + path + "' is a directory, not a file");
  }
  if (!S_ISREG(info.st_mode)) {
    throw InputError("'" + path + "' is not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError("cannot open '" + path + "' for reading");
  }
}

void checkInputFile(const std::string& path, double memoryLimit)
{
  requireRegularFile(path);
  struct stat info;
  ::stat(path.c_str(), &info);
  Budget budget(path, static_cast<double>(info.st_size), memoryLimit);
  const std::string ext = extensionOf(path);
  if (ext == ".vtu" || ext == ".vti" || ext == ".vtp" || ext == ".vtr" || ext == ".vts") {
    checkXML(path, budget);
  } else if (ext == ".vtk") {
    checkLegacy(path, budget);
  } else if (ext == ".ply") {
    checkPLY(path, budget);
  } else if (ext == ".stl") {
    checkSTL(path, budget);
  } else if (ext == ".obj" || ext == ".off" || ext == ".mesh") {
    checkText(path, ext);
  }
}
} // namespace mf

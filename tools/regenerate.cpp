// stabgeom_regenerate REPORT_DIR README CERTIFICATES: brings what follows from the
// committed report up to date with it, so that a built-in claim is one file:
//  - the README's verdict table (the rows after "| claim | verdict |") is rewritten from
//    REPORT_DIR/report.json;
//  - every refuted claim's certificate ("<id> <params>", as its re-check command prints
//    it) that CERTIFICATES does not hold yet is appended (the file is append-only).
// Run by tools/regenerate.sh after `stabgeom verify --all --out reports/generated/catalogue`.
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".regenerate-tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot replace " + path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: stabgeom_regenerate REPORT_DIR README CERTIFICATES\n";
    return 2;
  }
  try {
    const auto report = nlohmann::json::parse(read(std::string(argv[1]) + "/report.json"));
    std::string table, certificates;
    for (const auto& c : report["claims"]) {
      const std::string id = c["id"];
      table += "| `" + id + "` | " + c["verdict"].get<std::string>() +
               (c.contains("strength") ? " (" + c["strength"].get<std::string>() + ")" : "") + " |\n";
      if (!c.contains("certificate")) continue;
      std::string params = c["certificate"]["recheck"].get<std::string>();
      const auto at = params.find(" --params ");
      params = at == std::string::npos ? "" : params.substr(at + 10);
      if (params.size() >= 2 && params.front() == '\'') params = params.substr(1, params.size() - 2);
      certificates += id + " " + params + "\n";
    }
    // The README: replace the table's rows.
    const std::string readme = read(argv[2]);
    const std::string header = "| claim | verdict |\n|---|---|\n";
    const auto start = readme.find(header);
    if (start == std::string::npos) throw std::runtime_error(std::string(argv[2]) + " has no verdict table");
    auto end = start + header.size();
    while (readme.compare(end, 3, "| `") == 0) end = readme.find('\n', end) + 1;
    write(argv[2], readme.substr(0, start + header.size()) + table + readme.substr(end));
    // The certificates: append the new ones.
    const std::string known = read(argv[3]);
    std::set<std::string> lines;
    std::istringstream in(known);
    for (std::string line; std::getline(in, line);) lines.insert(line);
    std::string added;
    std::istringstream found(certificates);
    for (std::string line; std::getline(found, line);)
      if (!lines.count(line)) added += line + "\n", lines.insert(line);
    if (!added.empty()) write(argv[3], known + added);
    std::cout << "README verdict table: " << report["claims"].size() << " rows; certificates: "
              << std::count(added.begin(), added.end(), '\n') << " new\n";
  } catch (const std::exception& e) {
    std::cerr << "stabgeom_regenerate: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

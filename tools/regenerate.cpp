// stabgeom_regenerate REPORT_DIR README VERDICTS CERTIFICATES: brings what follows from the
// committed report up to date with it, so that a built-in claim is one file:
//  - the verdict table of VERDICTS (docs/verdicts.md: the rows after "| claim | verdict |")
//    and the README's counts (the rows after "| verdict | claims |") are rewritten from
//    REPORT_DIR/report.json;
//  - every refuted claim's certificate ("<id> <params>", as its re-check command prints
//    it) that CERTIFICATES does not hold yet is appended (the file is append-only).
// Run by tools/regenerate.sh after `stabgeom verify --all --out reports/generated/catalogue`.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>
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

// `text` with the rows of the table under `header` (a header line and its |---| line)
// replaced by `rows`.
std::string replace_table(const std::string& text, const std::string& header, const std::string& rows, const std::string& file) {
  const auto start = text.find(header);
  if (start == std::string::npos) throw std::runtime_error(file + " has no table " + header.substr(0, header.find('\n')));
  auto end = start + header.size();
  while (text.compare(end, 2, "| ") == 0) end = text.find('\n', end) + 1;
  return text.substr(0, start + header.size()) + rows + text.substr(end);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: stabgeom_regenerate REPORT_DIR README VERDICTS CERTIFICATES\n";
    return 2;
  }
  try {
    const auto report = nlohmann::json::parse(read(std::string(argv[1]) + "/report.json"));
    std::string table, certificates;
    std::map<std::string, int> counts;
    for (const auto& c : report["claims"]) {
      const std::string id = c["id"];
      const std::string label =
          c["verdict"].get<std::string>() + (c.contains("strength") ? " (" + c["strength"].get<std::string>() + ")" : "");
      table += "| `" + id + "` | " + label + " |\n";
      ++counts[label];
      if (!c.contains("certificate")) continue;
      std::string params = c["certificate"]["recheck"].get<std::string>();
      const auto at = params.find(" --params ");
      params = at == std::string::npos ? "" : params.substr(at + 10);
      if (params.size() >= 2 && params.front() == '\'') params = params.substr(1, params.size() - 2);
      certificates += id + " " + params + "\n";
    }
    // The tables: every claim's verdict, and the counts, strongest first.
    write(argv[3], replace_table(read(argv[3]), "| claim | verdict |\n|---|---|\n", table, argv[3]));
    std::string rows;
    for (const char* label : {"confirmed (proved)", "confirmed (argued)", "confirmed (exact-instances)",
                              "confirmed (no-counterexample)", "inconclusive", "refuted"})
      if (counts.count(label)) rows += "| " + std::string(label) + " | " + std::to_string(counts[label]) + " |\n";
    write(argv[2], replace_table(read(argv[2]), "| verdict | claims |\n|---|---|\n", rows, argv[2]));
    // The certificates: append the new ones.
    const std::string known = read(argv[4]);
    std::set<std::string> lines;
    std::istringstream in(known);
    for (std::string line; std::getline(in, line);) lines.insert(line);
    std::string added;
    std::istringstream found(certificates);
    for (std::string line; std::getline(found, line);)
      if (!lines.count(line)) added += line + "\n", lines.insert(line);
    if (!added.empty()) write(argv[4], known + added);
    std::cout << "verdict table: " << report["claims"].size() << " rows; certificates: "
              << std::count(added.begin(), added.end(), '\n') << " new\n";
  } catch (const std::exception& e) {
    std::cerr << "stabgeom_regenerate: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

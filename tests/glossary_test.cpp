// docs/glossary.md names every public name of the library's headers: types, functions and
// methods, fields, enumerators, constants and namespaces declared outside `detail` and outside
// private and protected sections. The headers are read by a small scanner (comments and strings
// dropped, braces tracked to tell a class body from a function body), so that a name added to the
// API without a glossary entry fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The code of a header without comments, string and character literals, or preprocessor lines.
std::string Code(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool lineStart = out.empty() || out.back() == '\n';
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') ++i;
      out += '\n';
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      i = text.find("*/", i + 2) + 1;
    } else if (c == '"' || c == '\'') {
      for (++i; i < text.size() && text[i] != c; ++i)
        if (text[i] == '\\') ++i;
      out += "0";
    } else if (c == '#' && lineStart) {
      while (i < text.size() && text[i] != '\n') ++i;
      out += '\n';
    } else {
      out += c;
    }
  }
  return out;
}

struct Scope {
  enum Kind { kNamespace, kClass, kEnum, kBlock } kind;
  bool hidden;           ///< Inside detail, or in a private or protected section.
  bool enclosingHidden;  ///< The scope it is declared in is hidden.
};

/// The names a declaration statement declares, separated by spaces, or "" (statements that are
/// not declarations).
std::string DeclaredName(std::string s) {
  static const std::regex templ(R"(^\s*template\s*<[^;{]*?>\s*)"), space(R"(\s+)");
  s = std::regex_replace(std::regex_replace(s, space, " "), templ, "");
  std::smatch m;
  static const std::regex type(R"(\b(?:class|struct|enum\s+class|enum)\s+(\w+)\s*(?:[:{]|$))");
  static const std::regex alias(R"(^\s*using\s+(\w+)\s*=)");
  if (std::regex_search(s, m, alias)) return m[1];
  if (std::regex_search(s, m, type)) return m[1];
  if (std::regex_search(s, std::regex(R"(^\s*(using|friend|return|typedef)\b)"))) return "";
  if (s.find("operator") != std::string::npos) return "";
  const std::size_t paren = s.find('(');
  const std::size_t equals = s.find('=');
  if (paren != std::string::npos && (equals == std::string::npos || paren < equals)) {
    const std::string head = s.substr(0, paren);
    if (std::regex_search(head, m, std::regex(R"((\w+)\s*$)"))) return m[1];
    return "";
  }
  // A variable or field; one statement may declare several ("T a = 1, b = 2;").
  std::string names, piece;
  int depth = 0;
  static const std::regex last(R"((\w+)\s*(?:\[[^\]]*\])?\s*(?:=.*)?$)");
  const auto take = [&] {
    if (std::regex_search(piece, m, last)) names += (names.empty() ? "" : " ") + m[1].str();
    piece.clear();
  };
  for (const char c : s) {
    depth += (c == '<' || c == '(' || c == '{') - (c == '>' || c == ')' || c == '}');
    if (c == ',' && depth == 0) {
      take();
    } else {
      piece += c;
    }
  }
  take();
  return names;
}

/// Every public name of one header.
std::set<std::string> PublicNames(const std::string& code) {
  static const std::regex ns(R"(\bnamespace\s+([\w:]*)\s*$)"), enumHead(R"(\benum\b)");
  static const std::regex classHead(R"(\b(class|struct)\s+\w+\s*(final\s*)?(:[^(]*)?$)");
  static const std::regex word(R"(\w+)"), access(R"(^\s*(public|private|protected)\s*$)");
  std::set<std::string> names;
  std::vector<Scope> scopes;
  std::string statement;
  const auto hidden = [&] { return !scopes.empty() && scopes.back().hidden; };
  const auto declares = [&] {
    return scopes.empty() || scopes.back().kind == Scope::kNamespace ||
           scopes.back().kind == Scope::kClass;
  };
  const auto add = [&](const std::string& declared) {
    std::stringstream each(declared);
    for (std::string name; each >> name;)
      if (name != "const" && name != "noexcept" && name != "override") names.insert(name);
  };
  for (const char c : code) {
    std::smatch m;
    if (c == '{') {
      Scope scope{Scope::kBlock, hidden(), hidden()};
      if (std::regex_search(statement, m, ns)) {
        const std::string name = m[1];
        scope = {Scope::kNamespace, hidden() || name.find("detail") != std::string::npos, hidden()};
        if (!scope.hidden) add(name.substr(name.rfind(':') + 1));
      } else if (declares() && std::regex_search(statement, enumHead)) {
        if (!hidden()) add(DeclaredName(statement));
        scope.kind = Scope::kEnum;
      } else if (declares() && std::regex_search(statement, classHead)) {
        if (!hidden()) add(DeclaredName(statement));
        // A class's members are private until "public:"; a struct's are public.
        const bool isClass = std::regex_search(statement, std::regex(R"(\bclass\s+\w)"));
        scope = {Scope::kClass, hidden() || isClass, hidden()};
      } else if (declares() && !hidden()) {
        add(DeclaredName(statement));  // a function with its body, or a member's brace initialiser
      }
      scopes.push_back(scope);
      statement.clear();
    } else if (c == '}') {
      if (!scopes.empty() && scopes.back().kind == Scope::kEnum && !hidden()) {
        std::stringstream values(statement);
        for (std::string value; std::getline(values, value, ',');)
          if (std::regex_search(value, m, word)) add(m[0]);
      }
      if (!scopes.empty()) scopes.pop_back();
      statement.clear();
    } else if (c == ';') {
      if (declares() && !hidden()) add(DeclaredName(statement));
      statement.clear();
    } else if (c == ':' && !scopes.empty() && scopes.back().kind == Scope::kClass &&
               std::regex_search(statement, m, access)) {
      scopes.back().hidden = scopes.back().enclosingHidden || m[1] != "public";
      statement.clear();
    } else {
      statement += c;
    }
  }
  return names;
}

TEST(Glossary, NamesEveryPublicNameOfTheHeaders) {
  const fs::path root(POINTMASS_SOURCE_DIR);
  const std::string glossary = Read(root / "docs" / "glossary.md");
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(root / "include" / "pointmass")) {
    if (entry.path().extension() != ".hpp" || entry.path().parent_path().filename() == "detail")
      continue;
    for (const std::string& name : PublicNames(Code(Read(entry.path())))) names.insert(name);
  }
  // The scanner must see the API: a few names it cannot miss.
  for (const char* known : {"TZbiorPunktowMaterialnych", "PrzygotujRuch", "polozenie", "Euler",
                            "TWiatr", "wspolczynnik", "sceny", "calkowanie"})
    EXPECT_EQ(names.count(known), 1u) << known;
  EXPECT_GT(names.size(), 150u);
  int missing = 0;
  for (const std::string& name : names)
    if (glossary.find("`" + name + "`") == std::string::npos && ++missing)
      ADD_FAILURE() << "docs/glossary.md lacks `" << name << "`";
  EXPECT_EQ(missing, 0);
}

}  // namespace

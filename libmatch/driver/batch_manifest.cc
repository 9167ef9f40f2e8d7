#include "libmatch/driver/batch_manifest.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <filesystem>
#include <map>
#include <set>

#include "libmatch/driver/config_inputs.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& file, const YAML::Node& node,
                       const std::string& message) {
  throw InputError(file + ":" + std::to_string(node.Mark().line + 1) + ": " + message);
}

std::string ReadString(const std::string& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) Fail(file, node, what + " must be a single value");
  return node.Scalar();
}

// Every key of `node` must be one of `allowed`; `prefix` names the enclosing section.
void CheckKeys(const std::string& file, const YAML::Node& node, const std::string& prefix,
               const std::set<std::string>& allowed, const std::string& hint) {
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Fail(file, kv.first, "unknown key '" + prefix + key + "' (allowed: " + list + ")" + hint);
    }
  }
}

// "set:" as a mapping {key.path: value} or a list of "key.path=value" strings.
std::vector<std::string> ReadOverrides(const std::string& file, const YAML::Node& node,
                                       const std::string& what) {
  std::vector<std::string> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  if (node.IsMap()) {
    for (const auto& kv : node) {
      YAML::Emitter e;
      e << YAML::Flow << kv.second;
      out.push_back(kv.first.as<std::string>() + "=" + e.c_str());
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& item : node) {
      const std::string s = ReadString(file, item, what + " entries");
      if (s.find('=') == std::string::npos || s.front() == '=')
        Fail(file, item, what + ": '" + s + "' is not key.path=value");
      out.push_back(s);
    }
  } else {
    Fail(file, node, what + " must be a mapping {key.path: value} or a list of \"key.path=value\"");
  }
  return out;
}

bool ValidName(const std::string& name) {
  if (name.empty() || name.front() == '.') return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' ||
          c == '-'))
      return false;
  return true;
}

std::string Absolute(const fs::path& p) { return fs::absolute(p).lexically_normal().string(); }

// A YAML single-quoted scalar: any path survives LoadMatchConfig's parsing of the override value.
std::string Quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

BatchManifest ReadBatchManifest(const std::string& path);

std::string Where(const BatchManifest& m, const BatchPair& p) {
  return m.path + ":" + std::to_string(p.line) + ": pair '" + p.name + "': ";
}

}  // namespace

const std::vector<std::string>& BatchDataFields() {
  // The config's own list of file fields (config_inputs.h), so the two never disagree.
  static const std::vector<std::string> fields = [] {
    std::vector<std::string> keys;
    for (const auto& [key, file] : ConfigInputFiles(MatchConfig())) keys.push_back(key);
    return keys;
  }();
  return fields;
}

BatchManifest LoadBatchManifest(const std::string& path) {
  // yaml-cpp's own conversions (a key that is a list, ...) are this file's errors too.
  try {
    return ReadBatchManifest(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

namespace {

BatchManifest ReadBatchManifest(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a manifest");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open manifest");
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  if (!root || !root.IsMap())
    throw InputError(path + ": a manifest is a mapping with a 'pairs' list");
  CheckKeys(path, root, "", {"description", "config", "set", "pairs"}, "");

  BatchManifest m;
  m.path = path;
  const fs::path base = fs::path(path).parent_path();
  if (root["description"]) m.description = ReadString(path, root["description"], "description");
  std::string default_config;
  if (root["config"]) default_config = ReadString(path, root["config"], "config");
  const std::vector<std::string> default_overrides = ReadOverrides(path, root["set"], "set");
  const YAML::Node pairs = root["pairs"];
  if (!pairs) throw InputError(path + ": 'pairs' (the list of mesh pairs) is missing");
  if (!pairs.IsSequence() || pairs.size() == 0)
    Fail(path, pairs, "'pairs' must be a non-empty list");

  std::map<std::string, int> seen;  // name -> line
  const std::set<std::string> data_sections = {"initial_map", "ground_truth"};
  for (size_t k = 0; k < pairs.size(); ++k) {
    const YAML::Node node = pairs[k];
    const std::string where = "pairs[" + std::to_string(k) + "]";
    if (!node.IsMap()) Fail(path, node, where + " must be a mapping (name, source, target, ...)");
    CheckKeys(path, node, where + ".",
              {"name", "group", "config", "source", "target", "initial_map", "ground_truth", "set"},
              " (other settings go in 'set')");
    BatchPair p;
    p.line = node.Mark().line + 1;
    for (const char* key : {"source", "target"}) {
      if (!node[key])
        Fail(path, node,
             where + ": '" + key + "' (a mesh path relative to the data root) is required");
      p.files.emplace_back(key, ReadString(path, node[key], where + "." + key));
    }
    for (const std::string& section : data_sections) {
      const YAML::Node s = node[section];
      if (!s) continue;
      if (!s.IsMap()) Fail(path, s, where + "." + section + " must be a mapping of data files");
      std::set<std::string> allowed;
      for (const std::string& field : BatchDataFields())
        if (field.rfind(section + ".", 0) == 0) allowed.insert(field.substr(section.size() + 1));
      CheckKeys(path, s, where + "." + section + ".", allowed,
                " (data files only; other settings go in 'set')");
      for (const auto& kv : s) {
        const std::string field = section + "." + kv.first.as<std::string>();
        p.files.emplace_back(field, ReadString(path, kv.second, where + "." + field));
      }
    }
    std::string config = default_config;
    if (node["config"]) config = ReadString(path, node["config"], where + ".config");
    if (config.empty())
      Fail(path, node,
           where + ": no config (give 'config' at the top of the manifest or in the pair)");
    p.config = fs::path(config).is_absolute() ? config : Absolute(base / config);
    if (node["name"]) {
      p.name = ReadString(path, node["name"], where + ".name");
    } else {
      p.name = fs::path(p.files[0].second).stem().string() + "-" +
               fs::path(p.files[1].second).stem().string();
    }
    if (!ValidName(p.name))
      Fail(path, node["name"] ? node["name"] : node,
           where + ": name '" + p.name +
               "' must be letters, digits, '.', '_', '+', '-' and not start with '.'");
    if (node["group"]) {
      p.group = ReadString(path, node["group"], where + ".group");
      if (!ValidName(p.group))
        Fail(path, node["group"],
             where + ": group '" + p.group + "' must be letters, digits, '.', '_', '+', '-'");
    }
    const auto [it, inserted] = seen.emplace(p.name, p.line);
    if (!inserted)
      Fail(path, node,
           where + ": name '" + p.name + "' already used by the pair on line " +
               std::to_string(it->second));
    p.overrides = default_overrides;
    for (std::string& o : ReadOverrides(path, node["set"], where + ".set"))
      p.overrides.push_back(std::move(o));
    m.pairs.push_back(std::move(p));
  }
  return m;
}

}  // namespace

Shard ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    size_t used_i = 0, used_n = 0;
    s.index = std::stoi(text.substr(0, slash), &used_i);
    s.count = std::stoi(text.substr(slash + 1), &used_n);
    if (used_i != slash || used_n != text.size() - slash - 1)
      throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw InputError("--shard '" + text + "': expected i/N with integers, e.g. 0/4");
  }
  if (s.count < 1) throw InputError("--shard '" + text + "': N must be ≥ 1");
  if (s.index < 0 || s.index >= s.count)
    throw InputError("--shard '" + text +
                     "': i is 0-based and must satisfy 0 ≤ i < N = " + std::to_string(s.count));
  return s;
}

std::vector<int> ShardPositions(int num_pairs, const Shard& shard) {
  std::vector<int> positions;
  for (int k = shard.index; k < num_pairs; k += shard.count) positions.push_back(k);
  return positions;
}

MatchConfig ResolveBatchPair(const BatchManifest& manifest, const BatchPair& pair,
                             const std::string& data_root, const std::string& output_root,
                             const std::vector<std::string>& extra_overrides) {
  std::vector<std::string> overrides = pair.overrides;
  for (const std::string& field : BatchDataFields()) {
    std::string value;
    for (const auto& [key, file] : pair.files)
      if (key == field)
        value = fs::path(file).is_absolute() ? file : Absolute(fs::path(data_root) / file);
    overrides.push_back(field + "=" + Quoted(value));
  }
  overrides.insert(overrides.end(), extra_overrides.begin(), extra_overrides.end());
  try {
    MatchConfig c = LoadMatchConfig(pair.config, overrides);
    c.output_directory = Absolute(fs::path(output_root) / pair.name);
    return c;
  } catch (const InputError& e) {
    throw InputError(Where(manifest, pair) + e.what());
  }
}

void CheckPairFiles(const BatchManifest& manifest, const BatchPair& pair, const MatchConfig& c) {
  for (const auto& [field, path] : ConfigInputFiles(c))
    if (!path.empty() && !fs::is_regular_file(path))
      throw InputError(Where(manifest, pair) + field + ": " + path + " does not exist");
}

}  // namespace libmatch

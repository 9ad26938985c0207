#ifndef RAILVBI_IO_CONFIG_YAML_H_
#define RAILVBI_IO_CONFIG_YAML_H_

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "railvbi/io/config.h"

namespace railvbi {

// Reads a YAML config into a resolved Config (defaults for what it does not say), applies
// `overrides` ("key.path=value", the value read as YAML, as from --set), and validates it.
// Throws InputError listing every problem at once, each with file, line and key, what was
// expected and what was found; unknown keys name the nearest valid key.
// A `provenance` section (written by the commands into run.yaml) is accepted and ignored.
Config LoadConfig(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from YAML text (`source_name` stands for the file name in messages).
Config ParseConfig(const std::string& yaml_text, const std::string& source_name,
                   const std::vector<std::string>& overrides = {});

// The resolved config as YAML, every key written; `provenance` (may be null) is appended as
// the `provenance` section. The result is itself a valid config.
std::string ConfigToYaml(const Config& config, const YAML::Node& provenance = YAML::Node());

// YAML text as a node; throws InputError "source:line:col: not valid YAML: ..." when it is not.
YAML::Node ParseYaml(const std::string& yaml_text, const std::string& source_name);

// Every key path a config may hold ("run.speed_kmh", "estimator.parameter_factors.k", ...), in
// the order run.yaml writes them: for checking the keys of a sweep before any case runs.
std::vector<std::string> ConfigKeyPaths();

}  // namespace railvbi

#endif  // RAILVBI_IO_CONFIG_YAML_H_

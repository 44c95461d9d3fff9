// The resolved tree (config.resolved.yaml): the yaml-cpp node a ConfigMap
// writes into, and its YAML text.
#include "quadtune/config/internal/resolved_tree.h"

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <utility>

namespace quadtune::config {

ResolvedTree::ResolvedTree()
    : node_(std::make_shared<Node>(Node{YAML::Node(YAML::NodeType::Map)})) {}

ResolvedTree::ResolvedTree(std::shared_ptr<Node> node) : node_(std::move(node)) {}

std::string EmitYaml(const ResolvedTree& tree) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << tree.node_->yaml;
  return std::string(out.c_str()) + "\n";
}

}  // namespace quadtune::config

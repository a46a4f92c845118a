#include "roost/behavior/loader.hpp"

#include <libxml/tree.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "nodes.hpp"
#include "roost/xml/document.hpp"
#include "roost/xml/node.hpp"
#include "roost/xml/schema.hpp"

namespace roost::behavior {
namespace {

using detail::BehaviorNode;
using detail::Edge;
using detail::LeafNode;
using detail::LoopNode;
using detail::Node;
using detail::PriorityNode;
using detail::SequenceNode;

// The compiled-in schema, compiled once (nullptr if it does not compile).
const xml::Schema* schema() {
  static const std::optional<xml::Schema> compiled =
      xml::Schema::compile(behaviorSchema(), "behavior.xsd", [](const xml::Problem&) {});
  return compiled ? &*compiled : nullptr;
}

using xml::attribute;

bool isElement(const xmlNode* n, const char* name = nullptr) {
  return n != nullptr && n->type == XML_ELEMENT_NODE && (name == nullptr || xml::is(n, name));
}

std::optional<double> parseFinite(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

class Builder {
 public:
  Builder(std::string file, const Registry& registry, std::vector<Diagnostic>& diagnostics)
      : file_(std::move(file)), registry_(registry), diagnostics_(diagnostics) {
    data_ = std::make_unique<detail::TreeData>();
    data_->source = file_;
  }

  std::unique_ptr<detail::TreeData> build(const xmlNode* top, const LoadOptions& options) {
    int index = 0;
    Node* first = nullptr;
    for (const xmlNode* c = top->children; c != nullptr; c = c->next) {
      if (!isElement(c)) continue;
      Node* node = create(c, "", ++index);
      if (first == nullptr) first = node;
    }
    if (!ok_) return nullptr;
    resolveReferences();
    if (!ok_) return nullptr;
    checkCycles();
    if (!ok_) return nullptr;

    std::string rootName = options.root;
    int rootLine = xml::line(top);
    if (rootName.empty()) rootName = attribute(top, "root").value_or("");
    if (rootName.empty() && first != nullptr) rootName = first->name;
    auto it = data_->byName.find(rootName);
    if (it == data_->byName.end()) {
      error(rootLine, "root behavior '" + rootName + "' is not defined in this file");
      return nullptr;
    }
    data_->root = it->second;
    data_->rootName = rootName;
    if (depthFrom(data_->root) > kMaxTreeDepth) {
      error(rootLine,
            "tree from root '" + rootName + "' is deeper than " + std::to_string(kMaxTreeDepth) + " levels");
      return nullptr;
    }
    warnUnreachable();
    for (auto& node : data_->nodes) {
      if (node->kind == detail::Kind::Behavior) static_cast<BehaviorNode&>(*node).finish();
    }
    return std::move(data_);
  }

 private:
  void error(int line, std::string message) {
    ok_ = false;
    diagnostics_.push_back({file_, line, std::move(message), false});
  }

  static std::string label(const Node& node) {
    return std::string(detail::kindName(node.kind)) + " '" + node.name + "'";
  }

  Expression expression(const xmlNode* el, const char* attr, const std::string& owner) {
    auto text = attribute(el, attr);
    if (!text) return {};
    std::string problem;
    auto parsed = Expression::parse(*text, registry_, problem);
    if (!parsed) {
      error(xml::line(el), owner + ": " + attr + "=\"" + *text + "\": " + problem);
      return {};
    }
    return std::move(*parsed);
  }

  bool flag(const xmlNode* el, const char* attr) {
    auto v = attribute(el, attr);
    return v && (*v == "true" || *v == "1");
  }

  Node* create(const xmlNode* el, const std::string& parent, int index) {
    const std::string tag(xml::name(el));
    std::unique_ptr<Node> node;
    if (tag == "leaf") {
      node = std::make_unique<LeafNode>();
    } else if (tag == "behavior") {
      node = std::make_unique<BehaviorNode>();
    } else if (tag == "sequence") {
      node = std::make_unique<SequenceNode>();
    } else if (tag == "loop") {
      node = std::make_unique<LoopNode>();
    } else if (tag == "priority") {
      node = std::make_unique<PriorityNode>();
    } else {
      error(xml::line(el),
            "unknown element <" + tag + ">, expected a behavior, leaf, sequence, loop or priority");
      return nullptr;
    }
    Node& n = *node;
    n.line = xml::line(el);
    if (auto name = attribute(el, "name")) {
      n.name = *name;
    } else {
      n.anonymous = true;
      const std::string kind = tag == "leaf" ? attribute(el, "type").value_or("leaf") : tag;
      n.name = (parent.empty() ? "" : parent + "/") + kind + "#" + std::to_string(index);
    }
    auto [it, inserted] = data_->byName.emplace(n.name, &n);
    if (!inserted) {
      error(n.line,
            "behavior name '" + n.name + "' is already used at line " + std::to_string(it->second->line));
    }
    const std::string owner = tag + " '" + n.name + "'";
    n.when = expression(el, "when", owner);
    n.goal = expression(el, "goal", owner);
    n.commit = flag(el, "commit");
    n.sicc = flag(el, "sicc");

    switch (n.kind) {
      case detail::Kind::Leaf:
        buildLeaf(static_cast<LeafNode&>(n), el, owner);
        break;
      case detail::Kind::Behavior:
        buildBehavior(static_cast<BehaviorNode&>(n), el, owner);
        break;
      case detail::Kind::Sequence: {
        auto& s = static_cast<SequenceNode&>(n);
        const std::string mode = attribute(el, "on-false").value_or("wait");
        s.onFalse = mode == "skip"   ? SequenceNode::OnFalse::Skip
                    : mode == "fail" ? SequenceNode::OnFalse::Fail
                                     : SequenceNode::OnFalse::Wait;
        s.children = edges(el, n.name);
        break;
      }
      case detail::Kind::Loop:
        buildLoop(static_cast<LoopNode&>(n), el, owner);
        break;
      case detail::Kind::Priority: {
        auto& p = static_cast<PriorityNode&>(n);
        p.preemptCommitted = attribute(el, "preempt").value_or("") == "always";
        p.children = edges(el, n.name);
        break;
      }
    }
    if (n.kind != detail::Kind::Leaf && n.kind != detail::Kind::Behavior) {
      // Sequence, loop and priority need children; the schema says so too, this keeps the engine safe.
      bool any = false;
      n.forEachEdge([&](Edge&) { any = true; });
      if (!any) error(n.line, owner + " has no children");
    }
    data_->nodes.push_back(std::move(node));
    return &n;
  }

  std::optional<Edge> edge(const xmlNode* el, const std::string& parent, int index) {
    Edge e;
    e.line = xml::line(el);
    if (isElement(el, "use")) {
      e.ref = attribute(el, "ref").value_or("");
      if (e.ref.empty()) {
        error(e.line, "<use> without ref");
        return std::nullopt;
      }
      e.when = expression(el, "when", "use of '" + e.ref + "'");
      return e;
    }
    e.node = create(el, parent, index);
    if (e.node == nullptr) return std::nullopt;
    return e;
  }

  // Anonymous children are named parent/kind#N, N counting all children of that parent (over every step and
  // slot).
  std::vector<Edge> edges(const xmlNode* el, const std::string& parent) {
    std::vector<Edge> out;
    int& index = childCount_[parent];
    for (const xmlNode* c = el->children; c != nullptr; c = c->next) {
      if (!isElement(c) || isElement(c, "arg")) continue;
      if (auto e = edge(c, parent, ++index)) out.push_back(std::move(*e));
    }
    return out;
  }

  void buildLeaf(LeafNode& n, const xmlNode* el, const std::string& owner) {
    const std::string type = attribute(el, "type").value_or("");
    n.type = registry_.findLeaf(type);
    if (n.type == nullptr) {
      error(n.line, owner + ": unknown behavior type '" + type +
                        "' (registered leaf types: " + joined(registry_.leafTypes()) + ")");
      return;
    }
    const std::string typed = "leaf '" + n.name + "' (type " + type + ")";
    std::map<std::string, ParamValue, std::less<>> given;
    for (xmlAttrPtr a = el->properties; a != nullptr; a = a->next) {
      const std::string name = reinterpret_cast<const char*>(a->name);
      if (isReservedAttribute(name)) continue;
      const ParamDef* def = n.type->findParam(name);
      if (def == nullptr) {
        std::vector<std::string> known;
        for (const ParamDef& p : n.type->params)
          known.push_back(p.name);
        error(n.line, typed + ": unknown parameter '" + name + "' (parameters: " + joined(known) + ")");
        continue;
      }
      const std::string text = attribute(el, name.c_str()).value_or("");
      std::string problem;
      if (auto value = def->parse(text, problem)) {
        given.emplace(name, std::move(*value));
      } else {
        error(n.line, typed + ": parameter '" + name + "' " + problem);
      }
    }
    for (const ParamDef& def : n.type->params) {
      auto it = given.find(def.name);
      if (it != given.end()) {
        n.values.emplace_back(&def, it->second);
      } else if (def.def) {
        n.values.emplace_back(&def, *def.def);
      } else {
        error(n.line, typed + ": missing required parameter " + def.describe());
      }
    }
    if (!ok_) return;
    try {
      n.leaf = n.type->make();
      for (const auto& [def, value] : n.values)
        def->assign(*n.leaf, value);
    } catch (const std::exception& e) {
      error(n.line, typed + ": could not be created: " + e.what());
    }
  }

  void buildBehavior(BehaviorNode& n, const xmlNode* el, const std::string& owner) {
    for (const xmlNode* s = el->children; s != nullptr; s = s->next) {
      if (!isElement(s, "step")) continue;
      BehaviorNode::StepDef step;
      step.line = xml::line(s);
      for (const xmlNode* sl = s->children; sl != nullptr; sl = sl->next) {
        if (!isElement(sl, "slot")) continue;
        BehaviorNode::Slot slot;
        slot.line = xml::line(sl);
        const std::string where = owner + " step " + std::to_string(n.steps.size() + 1) + " slot";
        slot.goalExpr = expression(sl, "goal", where);
        if (auto h = attribute(sl, "hysteresis")) {
          auto v = parseFinite(*h);
          if (!v || *v < 0 || *v > 1) {
            error(slot.line, where + ": hysteresis must be a number in [0, 1], got \"" + *h + "\"");
          } else {
            slot.hysteresis = *v;
          }
        }
        for (const xmlNode* a = sl->children; a != nullptr; a = a->next) {
          if (!isElement(a, "arg")) continue;
          const std::string name = attribute(a, "name").value_or("");
          const std::string text = attribute(a, "value").value_or("");
          auto v = parseFinite(text);
          if (!v) {
            error(xml::line(a),
                  where + ": goal argument '" + name + "' must be a finite number, got \"" + text + "\"");
            continue;
          }
          for (const GoalArg& g : slot.args) {
            if (g.name == name) error(xml::line(a), where + ": goal argument '" + name + "' given twice");
          }
          slot.args.push_back({name, *v});
        }
        slot.candidates = edges(sl, n.name);
        if (slot.candidates.empty()) error(slot.line, where + " has no candidates");
        step.slots.push_back(std::move(slot));
      }
      if (step.slots.empty()) error(step.line, owner + ": a step needs at least one slot");
      n.steps.push_back(std::move(step));
    }
    if (n.steps.empty()) error(n.line, owner + " has no steps");
  }

  void buildLoop(LoopNode& n, const xmlNode* el, const std::string& owner) {
    n.whileExpr = expression(el, "while", owner);
    if (auto d = attribute(el, "duration")) {
      auto v = parseFinite(*d);
      if (!v || *v < 0) {
        error(n.line, owner + ": duration must be a number of seconds >= 0, got \"" + *d + "\"");
      } else {
        n.duration = *v;
      }
    }
    if (auto c = attribute(el, "count")) {
      std::int64_t v = 0;
      auto [ptr, ec] = std::from_chars(c->data(), c->data() + c->size(), v);
      if (ec != std::errc() || ptr != c->data() + c->size() || v <= 0) {
        error(n.line, owner + ": count must be a positive integer below 2^63, got \"" + *c + "\"");
      } else {
        n.count = v;
      }
    }
    std::vector<Edge> children = edges(el, n.name);
    if (children.size() > 1) error(n.line, owner + " must have exactly one child");
    if (!children.empty()) n.child = std::move(children.front());
  }

  void resolveReferences() {
    for (auto& node : data_->nodes) {
      node->forEachEdge([&](Edge& e) {
        if (e.ref.empty()) return;
        auto it = data_->byName.find(e.ref);
        if (it == data_->byName.end()) {
          error(e.line, "reference to undefined behavior '" + e.ref + "' in " + label(*node));
          return;
        }
        e.node = it->second;
      });
    }
  }

  // Depth-first search with an explicit stack (deep files must not overflow the C++ stack).
  void checkCycles() {
    enum class Color : std::uint8_t { White, Gray, Black };
    std::map<const Node*, Color> color;
    struct Frame {
      Node* node;
      std::vector<Edge*> edges;
      std::size_t next = 0;
    };
    auto frameOf = [](Node* n) {
      Frame f{n, {}, 0};
      n->forEachEdge([&](Edge& e) { f.edges.push_back(&e); });
      return f;
    };
    std::set<std::string> reported;
    for (auto& start : data_->nodes) {
      if (color[start.get()] != Color::White) continue;
      std::vector<Frame> stack;
      stack.push_back(frameOf(start.get()));
      color[start.get()] = Color::Gray;
      while (!stack.empty()) {
        Frame& top = stack.back();
        if (top.next == top.edges.size()) {
          color[top.node] = Color::Black;
          stack.pop_back();
          continue;
        }
        Edge* e = top.edges[top.next++];
        Color& c = color[e->node];
        if (c == Color::White) {
          c = Color::Gray;
          stack.push_back(frameOf(e->node));
        } else if (c == Color::Gray) {
          std::string path;
          bool on = false;
          for (const Frame& f : stack) {
            if (f.node == e->node) on = true;
            if (on) path += f.node->name + " -> ";
          }
          path += e->node->name;
          if (reported.insert(path).second) {
            error(e->line, "cycle: " + path + " (a behavior may be shared, but not contain itself)");
          }
        }
      }
    }
  }

  int depthFrom(Node* root) {
    std::map<const Node*, int> depth;
    std::vector<std::pair<Node*, bool>> stack{{root, false}};
    while (!stack.empty()) {
      auto [node, expanded] = stack.back();
      stack.pop_back();
      if (depth.count(node) != 0) continue;
      if (!expanded) {
        stack.push_back({node, true});
        node->forEachEdge([&](Edge& e) {
          if (depth.count(e.node) == 0) stack.push_back({e.node, false});
        });
        continue;
      }
      int d = 1;
      node->forEachEdge([&](Edge& e) {
        auto it = depth.find(e.node);
        if (it != depth.end()) d = std::max(d, it->second + 1);
      });
      depth[node] = d;
      if (d > kMaxTreeDepth) return d;
    }
    return depth[root];
  }

  void warnUnreachable() {
    std::set<const Node*> reached;
    std::vector<Node*> stack{data_->root};
    while (!stack.empty()) {
      Node* n = stack.back();
      stack.pop_back();
      if (!reached.insert(n).second) continue;
      n->forEachEdge([&](Edge& e) { stack.push_back(e.node); });
    }
    for (auto& node : data_->nodes) {
      if (reached.count(node.get()) != 0 || node->anonymous) continue;
      diagnostics_.push_back(
          {file_, node->line, label(*node) + " is not reachable from root '" + data_->rootName + "'", true});
    }
  }

  std::string file_;
  const Registry& registry_;
  std::vector<Diagnostic>& diagnostics_;
  std::unique_ptr<detail::TreeData> data_;
  std::map<std::string, int> childCount_;
  bool ok_ = true;
};

}  // namespace

LoadResult loadTreeString(std::string_view xml, const std::string& sourceName, const Registry& registry,
                          const LoadOptions& options) {
  LoadResult result;
  const auto doc = xml::parse(xml, sourceName, xml::collectInto(result.diagnostics));
  if (!doc) return result;
  const xmlNode* top = doc->root();
  if (!isElement(top, "behaviors")) {
    result.diagnostics.push_back(
        {sourceName, xml::line(top),
         "the document element must be <behaviors>, found <" + std::string(xml::name(top)) + ">", false});
    return result;
  }
  const xml::Schema* checker = schema();
  if (checker == nullptr) {
    result.diagnostics.push_back(
        {sourceName, 0, "internal error: the compiled-in schema does not parse", false});
    return result;
  }
  if (!checker->validate(*doc, xml::collectInto(result.diagnostics))) return result;
  Builder builder(sourceName, registry, result.diagnostics);
  auto data = builder.build(top, options);
  if (data) result.tree = std::make_unique<Tree>(std::move(data));
  return result;
}

LoadResult loadTreeFile(const std::string& path, const Registry& registry, const LoadOptions& options) {
  LoadResult result;
  const auto text = xml::readFile(path, xml::collectInto(result.diagnostics));
  if (!text) return result;
  return loadTreeString(*text, path, registry, options);
}

}  // namespace roost::behavior

#pragma once
// A primitive behavior: a C++ class registered by name (see Registry::leaf). The loader creates one object
// per <leaf> element and sets its declared parameters from the XML attributes before the first tick.

#include "roost/behavior/context.hpp"
#include "roost/behavior/goal.hpp"
#include "roost/behavior/status.hpp"

namespace roost::behavior {

class Leaf {
 public:
  virtual ~Leaf() = default;

  // Called before the first tick of a run: the leaf was not running in the previous tick (or the tree was
  // just reloaded and this object is new).
  virtual void onEnter(Context&) {}

  // Capability for `goal` now (see Capability for the range). The default: always able, confidence 1.
  virtual Capability capability(const Context&, const Goal&) const { return {1.0, 1.0}; }

  // One cycle of work: read the world through the context, write requests through it.
  virtual Status tick(Context& context, const Goal& goal) = 0;
};

}  // namespace roost::behavior

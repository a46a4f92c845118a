#include "roost/behavior/generic_leaves.hpp"

namespace roost::behavior {
namespace {

class Wait final : public Leaf {
 public:
  double duration = 1.0;
  void onEnter(Context& context) override { start_ = context.time; }
  Status tick(Context& context, const Goal&) override {
    return context.time - start_ >= duration ? Status::Success : Status::Running;
  }

 private:
  double start_ = 0.0;
};

class Succeed final : public Leaf {
 public:
  Status tick(Context&, const Goal&) override { return Status::Success; }
};

class Fail final : public Leaf {
 public:
  Capability capability(const Context&, const Goal&) const override { return {0.0, 1.0}; }
  Status tick(Context&, const Goal&) override { return Status::Failure; }
};

}  // namespace

void registerGenericLeaves(Registry& registry) {
  registry.leaf<Wait>("wait", "running until `duration` has passed since it started, then success")
      .param("duration", &Wait::duration, Num().def(1.0).range(0.0, 3600.0).unit("s"));
  registry.leaf<Succeed>("succeed", "succeeds at once");
  registry.leaf<Fail>("fail", "fails at once; capability 0");
}

}  // namespace roost::behavior

// The opaque Workspace: its implementation made, moved and freed here, where it is complete.
#include "pose/workspace.hpp"

namespace footing {

Workspace::Workspace() : impl_(std::make_unique<Impl>()) {}
Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

}  // namespace footing

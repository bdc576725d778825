#include "scene/command.hpp"

#include <algorithm>

namespace airclay {

void CommandStack::execute(std::unique_ptr<Command> command, Scene& scene) {
  command->apply(scene);
  if (saved_ != kNever && saved_ > cursor_) saved_ = kNever;  // the saved state was on the redo branch dropped here
  ++revision_;
  history_.resize(cursor_);
  history_.push_back(std::move(command));
  cursor_ = history_.size();
}

bool CommandStack::undo(Scene& scene) {
  if (!can_undo()) return false;
  history_[--cursor_]->undo(scene);
  ++revision_;
  return true;
}

bool CommandStack::redo(Scene& scene) {
  if (!can_redo()) return false;
  history_[cursor_++]->apply(scene);
  ++revision_;
  return true;
}

bool CommandStack::dirty() const {
  if (saved_ == kNever) return true;
  const std::size_t from = std::min(saved_, cursor_), to = std::max(saved_, cursor_);
  for (std::size_t i = from; i < to; ++i)
    if (history_[i]->changes_document()) return true;
  return false;
}

}  // namespace airclay

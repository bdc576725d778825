#include "scene/command.hpp"

namespace airclay {

void CommandStack::execute(std::unique_ptr<Command> command, Scene& scene) {
  command->apply(scene);
  history_.resize(cursor_);
  history_.push_back(std::move(command));
  cursor_ = history_.size();
}

bool CommandStack::undo(Scene& scene) {
  if (!can_undo()) return false;
  history_[--cursor_]->undo(scene);
  return true;
}

bool CommandStack::redo(Scene& scene) {
  if (!can_redo()) return false;
  history_[cursor_++]->apply(scene);
  return true;
}

}  // namespace airclay

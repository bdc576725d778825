// Commands: every change to a scene is an object that can apply itself and undo itself. The stack
// keeps the history; a new command after undos drops the redo branch.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace airclay {

class Command {
 public:
  virtual ~Command() = default;
  virtual void apply(Scene& scene) = 0;
  virtual void undo(Scene& scene) = 0;
  virtual std::string name() const = 0;
};

class CommandStack {
 public:
  void execute(std::unique_ptr<Command> command, Scene& scene);
  bool undo(Scene& scene);  // false when there is nothing to undo
  bool redo(Scene& scene);
  bool can_undo() const { return cursor_ > 0; }
  bool can_redo() const { return cursor_ < history_.size(); }
  // Names of the commands that undo / redo would act on next (empty if none).
  std::string undo_name() const { return can_undo() ? history_[cursor_ - 1]->name() : ""; }
  std::string redo_name() const { return can_redo() ? history_[cursor_]->name() : ""; }
  std::size_t size() const { return history_.size(); }
  void clear() {
    history_.clear();
    cursor_ = 0;
  }

 private:
  std::vector<std::unique_ptr<Command>> history_;
  std::size_t cursor_ = 0;  // commands before the cursor are applied
};

}  // namespace airclay

// Commands: every change to a scene is an object that can apply itself and undo itself. The stack
// keeps the history; a new command after undos drops the redo branch. It also knows whether the
// scene has changes not yet saved: the commands between the point where it was last saved and the
// cursor, of those that change the document (a selection or a camera move alone do not).
#pragma once

#include <cstdint>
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
  // False for commands that change only how the scene is looked at or picked, not its content.
  virtual bool changes_document() const { return true; }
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
    saved_ = 0;
    ++revision_;
  }

  // The scene as it is now is what was saved (or loaded).
  void mark_saved() { saved_ = cursor_; }
  // The scene as it is now is not in any file (a recovered autosave, a scene made from nothing).
  void mark_unsaved() { saved_ = kNever; }
  // True when undoing or redoing back to the saved point would change the document.
  bool dirty() const;
  // Counts every execute, undo and redo: a change of it tells an autosave there is something new.
  std::uint64_t revision() const { return revision_; }

 private:
  static constexpr std::size_t kNever = ~std::size_t(0);
  std::vector<std::unique_ptr<Command>> history_;
  std::size_t cursor_ = 0;  // commands before the cursor are applied
  std::size_t saved_ = 0;   // the cursor when the scene was saved; kNever once that state is gone
  std::uint64_t revision_ = 0;
};

}  // namespace airclay

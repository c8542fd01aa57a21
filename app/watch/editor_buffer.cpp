#include "watch/editor_buffer.h"

#include "watch/atomic_write.h"
#include "watch/text_file.h"

namespace ps::live {

Result<EditorBuffer> EditorBuffer::open(const std::filesystem::path& path) {
  EditorBuffer b;
  b.path_ = path;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    auto text = readTextFile(path);
    if (!text) return Error{text.error()};
    b.text_ = *text;
    b.diskText_ = *text;
  }
  return b;
}

bool EditorBuffer::dirty() const { return text_ != diskText_; }

Status EditorBuffer::save() {
  if (auto written = writeFileAtomically(path_, text_); !written) return written;
  diskText_ = text_;
  conflict_ = false;
  return {};
}

EditorBuffer::DiskChange EditorBuffer::onDiskChanged(const std::string& diskContents) {
  if (diskContents == diskText_) return DiskChange::Ours;  // our own save, or a touch
  if (diskContents == text_) {
    // Someone saved exactly what we have: nothing to settle.
    diskText_ = diskContents;
    conflict_ = false;
    return DiskChange::Unchanged;
  }
  if (!dirty()) {
    text_ = diskContents;
    diskText_ = diskContents;
    return DiskChange::Reloaded;
  }
  // Keep the user's text, remember what disk has, and let them choose.
  pendingDisk_ = diskContents;
  conflict_ = true;
  return DiskChange::Conflict;
}

void EditorBuffer::reloadFromDisk() {
  if (!conflict_) return;
  text_ = pendingDisk_;
  diskText_ = pendingDisk_;
  conflict_ = false;
}

void EditorBuffer::keepMine() {
  if (!conflict_) return;
  // The disk's version is now the base we differ from, so a later save is a
  // deliberate overwrite and the buffer stays dirty until then.
  diskText_ = pendingDisk_;
  conflict_ = false;
}

}  // namespace ps::live

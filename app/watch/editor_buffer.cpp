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

Status EditorBuffer::save() {
  std::error_code ec;
  if (std::filesystem::exists(path_, ec)) {
    // The watcher reports a change a few milliseconds after it happens, and
    // only on the next frame: the disk itself is the one to ask.
    auto disk = readTextFile(path_);
    if (!disk) return fail("not saved: " + disk.error());
    if (*disk != diskText_ && *disk != text_) {
      if (!dirty()) {
        takeDiskText(*disk);  // nothing of ours to write: follow the disk
        return {};
      }
      pendingDisk_ = std::move(*disk);
      conflict_ = true;
      return fail("not saved: " + path_.string() +
                  " changed on disk since it was opened; choose Overwrite, Reload from disk or Show the difference");
    }
  }
  return overwrite();
}

Status EditorBuffer::overwrite() {
  if (auto written = writeFileAtomically(path_, text_); !written) return written;
  diskText_ = text_;
  conflict_ = false;
  return {};
}

EditorBuffer::DiskChange EditorBuffer::onDiskChanged(const std::string& diskContents) {
  if (diskContents == diskText_) {
    // Our own save, a touch, or the disk back at the text we last knew:
    // whatever it held in between no longer stands against our edits.
    conflict_ = false;
    return DiskChange::Ours;
  }
  if (diskContents == text_) {
    // Someone saved exactly what we have: nothing to settle.
    diskText_ = diskContents;
    conflict_ = false;
    return DiskChange::Unchanged;
  }
  if (!dirty() && !conflict_) {
    takeDiskText(diskContents);
    return DiskChange::Reloaded;
  }
  // Keep the user's text, remember what disk has, and let them choose.
  pendingDisk_ = diskContents;
  conflict_ = true;
  return DiskChange::Conflict;
}

void EditorBuffer::reloadFromDisk() {
  if (!conflict_) return;
  takeDiskText(pendingDisk_);
}

void EditorBuffer::takeDiskText(const std::string& disk) {
  text_ = disk;
  diskText_ = disk;
  conflict_ = false;
  ++diskRevision_;
}

}  // namespace ps::live

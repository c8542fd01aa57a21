#include "ui/code_palette.h"

namespace ps::ui::palette {

ImU32 token(editor::TokenKind kind) {
  using editor::TokenKind;
  switch (kind) {
    case TokenKind::Plain: return IM_COL32(212, 212, 212, 255);
    case TokenKind::Keyword: return IM_COL32(86, 156, 214, 255);
    case TokenKind::Type: return IM_COL32(78, 201, 176, 255);
    case TokenKind::Function: return IM_COL32(220, 220, 170, 255);
    case TokenKind::Variable: return IM_COL32(156, 220, 254, 255);
    case TokenKind::Number: return IM_COL32(181, 206, 168, 255);
    case TokenKind::Comment: return IM_COL32(106, 153, 85, 255);
    case TokenKind::Preprocessor: return IM_COL32(197, 134, 192, 255);
    case TokenKind::Punctuation: return IM_COL32(170, 170, 170, 255);
  }
  return IM_COL32(255, 255, 255, 255);
}

ImU32 severity(editor::Severity s, int alpha) {
  switch (s) {
    case editor::Severity::Error: return IM_COL32(235, 80, 80, alpha);
    case editor::Severity::Warning: return IM_COL32(230, 185, 60, alpha);
    case editor::Severity::Note: return IM_COL32(150, 150, 160, alpha);
  }
  return IM_COL32(255, 255, 255, alpha);
}

}  // namespace ps::ui::palette

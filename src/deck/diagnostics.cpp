#include "deck/diagnostics.hpp"

#include <algorithm>
#include <memory>

namespace imra::deck {

void Diagnostics::error(const SourceLocation& at, std::string message, int width, std::string hint) {
  items_.push_back({Severity::Error, at, width, std::move(message), std::move(hint)});
  ++errors_;
}

void Diagnostics::warning(const SourceLocation& at, std::string message, int width, std::string hint) {
  items_.push_back({Severity::Warning, at, width, std::move(message), std::move(hint)});
  ++warnings_;
}

void Diagnostics::error(std::string file, std::string message) {
  SourceLocation at;
  at.file = std::make_shared<const std::string>(std::move(file));
  error(at, std::move(message));
}

std::string format_diagnostic(const Diagnostic& d) {
  const char* kind = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "note";
  std::string out = d.where.str() + ": " + kind + ": " + d.message + "\n";
  if (d.where.text && d.where.line > 0) {
    out += "    " + *d.where.text + "\n";
    if (d.where.column > 0) {
      out += "    " + std::string(static_cast<size_t>(d.where.column - 1), ' ') + "^";
      out += std::string(static_cast<size_t>(std::max(0, d.width - 1)), '~') + "\n";
    }
  }
  if (!d.hint.empty()) out += d.where.str() + ": note: " + d.hint + "\n";
  return out;
}

void Diagnostics::print(std::ostream& os) const {
  for (const auto& d : items_) os << format_diagnostic(d);
  if (errors_ || warnings_)
    os << errors_ << (errors_ == 1 ? " error" : " errors") << ", " << warnings_
       << (warnings_ == 1 ? " warning" : " warnings") << "\n";
}

}  // namespace imra::deck

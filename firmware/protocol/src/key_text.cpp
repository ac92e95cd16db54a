#include "tandem/protocol/key_text.hpp"

namespace tandem::protocol {
namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

struct Word {
  const char* text = nullptr;
  std::size_t size = 0;
};

bool equals(const Word& w, const char* s) {
  std::size_t i = 0;
  for (; i < w.size; ++i)
    if (s[i] != w.text[i]) return false;
  return s[i] == '\0';
}

KeyTextResult failure(KeyTextError e, int line, int count = 0) {
  KeyTextResult r;
  r.error = e;
  r.line = line;
  r.count = count;
  return r;
}

// The key line's three words into `key`.
KeyTextResult parseKeyLine(const Word* words, int line) {
  if (!equals(words[0], "tandem-key")) return failure(KeyTextError::kForm, line);
  int id = 0;
  for (std::size_t i = 0; i < words[1].size; ++i) {
    const char c = words[1].text[i];
    if (c < '0' || c > '9' || id > 255) return failure(KeyTextError::kKeyId, line);
    id = 10 * id + (c - '0');
  }
  if (id < 1 || id > 255) return failure(KeyTextError::kKeyId, line);
  if (words[2].size != 32) return failure(KeyTextError::kKeyLength, line, static_cast<int>(words[2].size));
  KeyTextResult r;
  for (int i = 0; i < 16; ++i) {
    const int high = hexDigit(words[2].text[2 * i]), low = hexDigit(words[2].text[2 * i + 1]);
    if (high < 0 || low < 0) return failure(KeyTextError::kHexDigit, line, 2 * i + (high < 0 ? 1 : 2));
    r.key.key.bytes[i] = static_cast<std::uint8_t>(16 * high + low);
  }
  r.key.id = static_cast<std::uint8_t>(id);
  r.line = line;
  return r;
}

}  // namespace

KeyTextResult parseKeyText(const char* text, std::size_t size) {
  KeyTextResult found;
  bool have_key = false;
  int line = 0;
  std::size_t i = 0;
  while (i < size) {
    ++line;
    Word words[4];
    int count = 0;
    while (i < size && text[i] != '\n') {
      if (blank(text[i])) {
        ++i;
        continue;
      }
      Word w{text + i, 0};
      while (i < size && text[i] != '\n' && !blank(text[i])) ++i, ++w.size;
      if (count < 4) words[count] = w;
      ++count;
    }
    ++i;  // the newline
    if (count == 0 || words[0].text[0] == '#') continue;
    if (have_key) return failure(KeyTextError::kSecondKey, line);
    if (count != 3) return failure(KeyTextError::kForm, line);
    found = parseKeyLine(words, line);
    if (found.error != KeyTextError::kNone) return found;
    have_key = true;
  }
  return have_key ? found : failure(KeyTextError::kNoKey, 0);
}

const char* keyTextErrorText(KeyTextError e) {
  switch (e) {
    case KeyTextError::kNone:
      return "no error";
    case KeyTextError::kForm:
      return "expected `tandem-key <id> <32 hex digits>`";
    case KeyTextError::kKeyId:
      return "key id: expected 1 .. 255";
    case KeyTextError::kKeyLength:
      return "key: expected 32 hex digits, got";
    case KeyTextError::kHexDigit:
      return "key: not a hex digit at";
    case KeyTextError::kSecondKey:
      return "a second key (one key per file)";
    case KeyTextError::kNoKey:
      return "no `tandem-key` line";
  }
  return "unknown error";
}

}  // namespace tandem::protocol

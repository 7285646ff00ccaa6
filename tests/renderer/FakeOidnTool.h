#pragma once
// Shell scripts named oidnDenoise that stand in for OIDN's tool in tests: they parse the
// arguments Lucent passes, log them, and then do what the test needs (copy the colour input to
// the output, fail, write garbage, hang).
#include <QString>

namespace lucent::test {

/// Writes DIR/oidnDenoise (mode 0755): logs its arguments to DIR/args.txt, sets $hdr and $out
/// from --hdr and -o, then runs `action` (a line of sh).
void writeFakeOidnTool(const QString& dir, const QString& action);

inline const char* kCopyAction = "cp \"$hdr\" \"$out\"";
inline const char* kFailAction = "echo 'oidnDenoise: this CPU is not supported' >&2; exit 2";
inline const char* kGarbageAction = "echo nonsense > \"$out\"";
inline const char* kHangAction = "exec sleep 30";

} // namespace lucent::test

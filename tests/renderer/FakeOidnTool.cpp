#include "FakeOidnTool.h"

#include <QFile>

namespace lucent::test {

void writeFakeOidnTool(const QString& dir, const QString& action)
{
    const QString script = QStringLiteral("#!/bin/sh\n"
                                          "echo \"$@\" > '%1/args.txt'\n"
                                          "hdr=''; out=''\n"
                                          "while [ $# -gt 0 ]; do\n"
                                          "  case \"$1\" in\n"
                                          "    --hdr) hdr=\"$2\"; shift 2 ;;\n"
                                          "    -o) out=\"$2\"; shift 2 ;;\n"
                                          "    *) shift ;;\n"
                                          "  esac\n"
                                          "done\n"
                                          "%2\n")
                               .arg(dir, action);
    QFile f(dir + QStringLiteral("/oidnDenoise"));
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        qFatal("cannot write the fake oidnDenoise");
    f.write(script.toUtf8());
    f.close();
    f.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner | QFile::ReadGroup | QFile::ExeGroup |
                     QFile::ReadOther | QFile::ExeOther);
}

} // namespace lucent::test

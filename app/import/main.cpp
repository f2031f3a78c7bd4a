// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-import FILE [--animation N] [--lang CODE]: the helper process in which the editor
// and mocapcut-cli let Assimp read FBX, glTF and Collada files, so that a file that crashes
// or hangs Assimp costs only its own import. Not meant to be run by hand: it writes the take
// in binary (TakeCodec) to standard output.
#include "i18n/translationmanager.h"
#include "io/assimpimportprocess.h"

#include <QCoreApplication>

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    mocapcut::TranslationManager translations;
    translations.setLanguage(mocapcut::TranslationManager::languageFromArguments(QCoreApplication::arguments()));
    return mocapcut::AssimpImportProcess::runHelper(QCoreApplication::arguments().mid(1));
}

#ifndef RAILVBI_APPS_VERSION_H_
#define RAILVBI_APPS_VERSION_H_

namespace railvbi::app {

// "railvbi 0.1.0 (git 1a2b3c4d5e6f)": the project's version and, built from a git checkout, its
// commit ("-dirty" with uncommitted changes). Generated at build time (cmake/write_version.cmake).
const char* VersionText();

}  // namespace railvbi::app

#endif  // RAILVBI_APPS_VERSION_H_

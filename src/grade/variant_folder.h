// A private folder for the shader variants grading builds (catalogue mistakes, mutants): made
// with mkdtemp (a name no one else can take or predict), removed with everything in it when
// this goes, and forgotten as inputs read (util/files.h): a file written after may take a
// variant's inode.
#pragma once

#include <string>
#include <vector>

namespace phong {

class VariantFolder {
 public:
  VariantFolder();  // throws phong::Error where the temporary folder cannot be made
  ~VariantFolder();
  VariantFolder(const VariantFolder&) = delete;
  VariantFolder& operator=(const VariantFolder&) = delete;

  // `text` written as a file of this folder; its path. `name` is made safe for a file name.
  std::string write(const std::string& name, const std::string& text);

 private:
  std::string path_;
  std::vector<std::string> written_paths_;
};

}  // namespace phong

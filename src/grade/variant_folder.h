// A private folder for the shader variants grading builds (catalogue mistakes, mutants): made
// with mkdtemp (a name no one else can take or predict), removed with everything in it when
// this goes, and forgotten as inputs read (util/files.h): a file written after may take a
// variant's inode.
#pragma once

#include <string>
#include <vector>

namespace phong {

// Where VariantFolders are made in this process and its children while it lives: a
// GradeTempRoot's folder (else the system's temporary folder); then the root as it was.
class VariantRootScope {
 public:
  explicit VariantRootScope(const std::string& folder);
  ~VariantRootScope();
  VariantRootScope(const VariantRootScope&) = delete;
  VariantRootScope& operator=(const VariantRootScope&) = delete;

 private:
  std::string previous_;
};

// A grading's own temporary folder, made by the parent before its sandbox (which may be killed
// at any point: what the child leaves, this removes). Its `owner` file holds this process's
// pid: a folder whose owner is dead (a grader killed with -9) is removed by the next grader.
class GradeTempRoot {
 public:
  GradeTempRoot();  // cleans the dead ones, makes its own; throws phong::Error
  ~GradeTempRoot();
  GradeTempRoot(const GradeTempRoot&) = delete;
  GradeTempRoot& operator=(const GradeTempRoot&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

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

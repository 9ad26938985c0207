#ifndef RAILVBI_IO_CSV_READER_H_
#define RAILVBI_IO_CSV_READER_H_

#include <Eigen/Core>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace railvbi {

// A numeric CSV file read whole: one header line of column names, then rows of numbers.
class CsvTable {
 public:
  // Reads `path`. Throws InputError naming the file and line for an unreadable file, an empty
  // or duplicate header name, a row with the wrong number of fields, or a field that is not a
  // finite number (but NaN, written "nan" or left empty, in the columns of `may_be_nan`: values
  // that were not computed, or were lost). Blank lines are skipped; spaces around fields and
  // CRLF endings are allowed.
  static CsvTable Read(const std::string& path, const std::set<std::string>& may_be_nan = {});
  // The same with the columns that may hold NaN chosen by name.
  static CsvTable Read(const std::string& path,
                       const std::function<bool(const std::string& column)>& may_be_nan);

  const std::string& source() const { return source_; }
  int num_rows() const { return rows_; }
  const std::vector<std::string>& header() const { return header_; }
  bool Has(const std::string& name) const { return columns_.count(name) > 0; }
  // The column `name`; throws InputError naming the file, the column and the columns there are.
  const Eigen::VectorXd& Column(const std::string& name) const;

 private:
  std::string source_;
  std::vector<std::string> header_;
  std::map<std::string, Eigen::VectorXd> columns_;
  int rows_ = 0;
};

}  // namespace railvbi

#endif  // RAILVBI_IO_CSV_READER_H_

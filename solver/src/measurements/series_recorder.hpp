// The time series of a run: named columns with units, one row per output.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace triax {

class SeriesRecorder {
 public:
  struct Column {
    std::string name, unit;
    std::vector<double> values;  // integer columns hold whole numbers (exact below 2^53)
    std::string description;     // the dataset's `description` attribute
    bool integer = false;        // written as int64
  };

  // Columns are declared once, in output order.
  void declare(const std::string& name, const std::string& unit, const std::string& description = "",
               bool integer = false) {
    columns_.push_back({name, unit, {}, description, integer});
  }

  // A row is filled column by column in declaration order.
  class Row {
   public:
    explicit Row(SeriesRecorder& r) : r_(r) {}
    Row& operator()(double v) {
      r_.columns_.at(i_++).values.push_back(v);
      return *this;
    }
    ~Row() noexcept(false) {
      if (i_ != r_.columns_.size() && std::uncaught_exceptions() == 0)
        throw std::logic_error("series row has " + std::to_string(i_) + " values for " +
                               std::to_string(r_.columns_.size()) + " columns");
    }

   private:
    SeriesRecorder& r_;
    std::size_t i_ = 0;
  };
  Row row() { return Row(*this); }

  const std::vector<Column>& columns() const { return columns_; }
  std::vector<Column>& columns() { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_[0].values.size(); }

 private:
  std::vector<Column> columns_;
};

}  // namespace triax

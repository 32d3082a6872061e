// The rows a long stream makes many of (one per unit, frame, picture or patch lineage), in pages
// of fixed size: the most recently used pages stay in memory, the others go to a temporary
// file, so the analyzer's memory does not grow with the stream's length (docs/limits.md).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

namespace v3c::analyzer {

// How a store pages: the defaults keep at most 1 MiB of a store in memory; tests make pages
// small to page often.
struct RowPaging {
  size_t page_bytes = size_t{1} << 16;
  size_t resident_pages = 16;  // at least 2
};

template <class T>
class RowStore {
  static_assert(std::is_trivially_copyable_v<T>, "rows go to a file as bytes");
  static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__, "pages come from operator new");

 public:
  explicit RowStore(RowPaging paging = {})
      : rows_per_page_(paging.page_bytes / sizeof(T) ? paging.page_bytes / sizeof(T) : 1),
        max_resident_(paging.resident_pages < 2 ? 2 : paging.resident_pages) {}
  RowStore(RowStore&&) noexcept = default;
  RowStore& operator=(RowStore&&) noexcept = default;

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // Whether pages went to the temporary file (tests).
  bool spilled() const { return file_ != nullptr; }

  void push_back(const T& row) {
    resize(size_ + 1);
    (*this)[size_ - 1] = row;
  }
  // New rows are T{}.
  void resize(size_t n) {
    while (size_ < n) {
      const size_t page = size_ / rows_per_page_;
      if (page == pages_.size()) pages_.emplace_back();
      const size_t in_page = size_ % rows_per_page_;
      const size_t fill = std::min(n - size_, rows_per_page_ - in_page);
      T* rows = load(page);
      for (size_t i = 0; i < fill; ++i) new (rows + in_page + i) T{};
      pages_[page].dirty = true;
      hot_ = page;  // the page of the last access, always: it has the latest use stamp
      hot_rows_ = rows;
      hot_dirty_ = true;
      size_ += fill;
    }
    made_ = std::max(made_, size_);
    if (n < size_) size_ = n;
  }

  // A row, paged in if it was out. The reference stays valid through one access to another
  // row of this store (the page just used is never the one put out), not through two.
  T& operator[](size_t i) {
    const size_t page = i / rows_per_page_;
    if (page != hot_ || !hot_dirty_) {
      hot_rows_ = load(page);
      pages_[page].dirty = true;
      hot_ = page;
      hot_dirty_ = true;
    }
    return hot_rows_[i % rows_per_page_];
  }
  const T& operator[](size_t i) const {
    const size_t page = i / rows_per_page_;
    if (page != hot_) {
      hot_rows_ = load(page);
      hot_ = page;
      hot_dirty_ = false;
    }
    return hot_rows_[i % rows_per_page_];
  }
  T& back() { return (*this)[size_ - 1]; }
  const T& back() const { return (*this)[size_ - 1]; }

  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = T;
    using difference_type = std::ptrdiff_t;
    using pointer = const T*;
    using reference = const T&;
    const_iterator() = default;
    const_iterator(const RowStore* store, size_t i) : store_(store), i_(i) {}
    const T& operator*() const { return (*store_)[i_]; }
    const T* operator->() const { return &(*store_)[i_]; }
    const_iterator& operator++() {
      ++i_;
      return *this;
    }
    const_iterator operator++(int) {
      const_iterator old = *this;
      ++i_;
      return old;
    }
    bool operator==(const const_iterator& o) const { return i_ == o.i_; }
    bool operator!=(const const_iterator& o) const { return i_ != o.i_; }

   private:
    const RowStore* store_ = nullptr;
    size_t i_ = 0;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size_}; }

 private:
  // A page's memory is not initialized when allocated: a row is made when the store grows to
  // it (or read from the file), so that a short stream's tables touch only the memory they use.
  struct FreeRows {
    void operator()(T* rows) const { ::operator delete(rows); }
  };
  struct Page {
    std::unique_ptr<T, FreeRows> rows;  // null while out
    bool on_file = false;               // a copy of the page is in the file
    bool dirty = false;                 // the rows in memory differ from that copy
    uint64_t used = 0;                  // when last used
  };
  struct CloseFile {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };

  T* load(size_t page) const {
    Page& p = pages_[page];
    p.used = ++clock_;
    if (p.rows) return p.rows.get();
    if (resident_.size() >= max_resident_ && !spill_failed_) put_out_least_recent();
    p.rows.reset(static_cast<T*>(::operator new(rows_per_page_ * sizeof(T))));
    if (p.on_file && !read_page(page, p.rows.get())) {
      // The file lost the page (it cannot: it is ours): rows read as T{}, and stay in memory.
      for (size_t i = 0; i < rows_per_page_; ++i) new (p.rows.get() + i) T{};
      spill_failed_ = true;
    }
    resident_.push_back(page);
    return p.rows.get();
  }

  void put_out_least_recent() const {
    size_t oldest = 0;
    for (size_t k = 1; k < resident_.size(); ++k)
      if (pages_[resident_[k]].used < pages_[resident_[oldest]].used) oldest = k;
    const size_t page = resident_[oldest];
    if (page == hot_) hot_ = SIZE_MAX;  // cannot be (it has the latest stamp), kept safe
    Page& p = pages_[page];
    if (p.dirty || !p.on_file) {
      // Rows the store never grew to were never made: their bytes go to the file as zeros.
      const size_t first = page * rows_per_page_;
      const size_t made = made_ > first ? std::min(made_ - first, rows_per_page_) : 0;
      std::memset(static_cast<void*>(p.rows.get() + made), 0, (rows_per_page_ - made) * sizeof(T));
      if (!write_page(page, p.rows.get())) {
        spill_failed_ = true;  // no temporary file: every page stays in memory from now on
        return;
      }
      p.on_file = true;
      p.dirty = false;
    }
    p.rows.reset();
    resident_[oldest] = resident_.back();
    resident_.pop_back();
  }

  bool seek(size_t page) const {
    const auto at = static_cast<off_t>(page) * static_cast<off_t>(rows_per_page_ * sizeof(T));
    return fseeko(file_.get(), at, SEEK_SET) == 0;
  }
  bool write_page(size_t page, const T* rows) const {
    if (!file_) file_.reset(std::tmpfile());
    if (!file_ || !seek(page)) return false;
    return std::fwrite(rows, sizeof(T), rows_per_page_, file_.get()) == rows_per_page_;
  }
  bool read_page(size_t page, T* rows) const {
    if (!file_ || !seek(page)) return false;
    return std::fread(rows, sizeof(T), rows_per_page_, file_.get()) == rows_per_page_;
  }

  size_t rows_per_page_;
  size_t max_resident_;
  size_t size_ = 0;
  size_t made_ = 0;  // rows below it were made (the most the store ever held)
  mutable std::vector<Page> pages_;
  mutable std::vector<size_t> resident_;  // pages in memory
  mutable std::unique_ptr<std::FILE, CloseFile> file_;
  mutable uint64_t clock_ = 0;
  // The page the last row access was in, taken again without load() (rows run page by page):
  // its rows, and whether it was marked dirty since it was loaded.
  mutable size_t hot_ = SIZE_MAX;
  mutable T* hot_rows_ = nullptr;
  mutable bool hot_dirty_ = false;
  mutable bool spill_failed_ = false;
};

}  // namespace v3c::analyzer

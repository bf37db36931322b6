#include "compute/opencl/opencl_backend.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>

#include "compute/opencl/cl_devices.h"
#include "compute/opencl/cl_handle.h"

namespace clearance::compute {

extern const char* const kKernelSource;

namespace {

// Fault injection for the tests (CLEARANCE_FAULT=build, alloc or query): the
// paths a broken driver, a full device or one lost mid-query take, on any machine.
bool fault(const char* what) {
  const char* f = std::getenv("CLEARANCE_FAULT");
  return f && std::strcmp(f, what) == 0;
}


constexpr size_t kLocalSize = 64;  // one launch shape for every kernel: PoCL specialises per shape

struct LocalBytes {
  size_t bytes;
};

class OpenClBackend;

// A device copy of a host vector that only grows: the tail since the last sync is
// written, and the buffer is made anew (twice the size) when it is full.
struct GrownBuffer {
  ClMem mem;
  size_t capacity = 0, synced = 0;  // bytes
};

struct ClHeldPatches : HeldPatches {
  const PatchSet *a, *b;
  GrownBuffer ra, ea, pa, sa, rb, eb, pb, sb;
};

struct ClResident : Resident {
  ClMem faces, cell_first, points, classes, k, piece_first, piece_points, piece_grow, nodes, motion;
  int has_pieces = 0;
  std::vector<ClMem> links, parent_first;
};

struct ClPairTables : PairTables {
  ClMem a, b, ca, cb;
};

class OpenClBackend : public Backend {
 public:
  OpenClBackend(cl_platform_id platform, cl_device_id device) : device_(device) {
    name_ = cl_platform_string(platform, CL_PLATFORM_NAME) + ": " + cl_device_string(device, CL_DEVICE_NAME);
    if (cl_device_string(device, CL_DEVICE_EXTENSIONS).find("cl_khr_fp64") == std::string::npos)
      throw DeviceError("OpenCL device " + name_ + " lacks double precision (cl_khr_fp64)");
    cl_int err;
    cl_context_properties props[] = {CL_CONTEXT_PLATFORM, cl_context_properties(platform), 0};
    ctx_ = ClContext(clCreateContext(props, 1, &device, nullptr, nullptr, &err));
    check(err, "clCreateContext");
    queue_ = ClQueue(clCreateCommandQueue(ctx_.get(), device, 0, &err));
    check(err, "clCreateCommandQueue");
    // CLEARANCE_FAULT=build (a test hook): the device's compiler sees a broken program.
    const std::string source = std::string(kKernelSource) + (fault("build") ? "\n#error injected build failure\n" : "");
    const char* src = source.c_str();
    program_ = ClProgram(clCreateProgramWithSource(ctx_.get(), 1, &src, nullptr, &err));
    check(err, "clCreateProgramWithSource");
    err = clBuildProgram(program_.get(), 1, &device, "-cl-std=CL1.2", nullptr, nullptr);
    if (err != CL_SUCCESS) {
      size_t n = 0;
      clGetProgramBuildInfo(program_.get(), device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &n);
      std::string log(n, '\0');
      clGetProgramBuildInfo(program_.get(), device, CL_PROGRAM_BUILD_LOG, n, log.data(), nullptr);
      throw DeviceError("OpenCL: clBuildProgram failed on " + name_ + ": " + cl_error_name(err) + "\n" + log);
    }
    warm();
  }

  std::string name() const override { return name_; }
  BackendKind kind() const override { return BackendKind::opencl; }

  void grid_points(const BodyTables& t, std::vector<double>& points, std::vector<float>& normals) override {
    ClMem faces = upload(t.faces), first = upload(t.grid_first), knots = upload(t.knots), poles = upload(t.poles),
          lines = upload(t.lines);
    ClMem p = alloc(3 * sizeof(double) * t.npoints), n = alloc(3 * sizeof(float) * t.npoints);
    run("grid_points", t.npoints, faces, int(t.faces.size()), first, knots, poles, lines, p, n, t.npoints);
    read(p, points, 3 * size_t(t.npoints));
    read(n, normals, 3 * size_t(t.npoints));
  }

  void classify_cells(const BodyTables& t, std::vector<uint8_t>& classes) override {
    ClMem faces = upload(t.faces), first = upload(t.cell_first), lines = upload(t.lines), segs = upload(t.segs);
    ClMem out = alloc(t.ncells);
    run("classify_cells", t.ncells, faces, int(t.faces.size()), first, lines, segs, out, t.ncells);
    read(out, classes, t.ncells);
  }

  void leaf_cells(const BodyTables& t, const std::vector<double>& points, const std::vector<uint8_t>& classes,
                  std::vector<float>& k, std::vector<Box>& nodes) override {
    ClMem faces = upload(t.faces), first = upload(t.cell_first), lines = upload(t.lines),
          spans = upload(t.span_bounds), p = upload(points), cls = upload(classes);
    ClMem kk = alloc(4 * sizeof(float) * t.ncells);
    ClMem nn = upload(std::vector<Box>(t.nnodes, empty_box()));
    run("leaf_cells", t.ncells, faces, int(t.faces.size()), first, lines, spans, p, cls, kk, nn, t.ncells);
    read(kk, k, 4 * size_t(t.ncells));
    read(nn, nodes, t.nnodes);
  }

  void build_parents(const BodyTables& t, std::vector<Box>& nodes) override {
    ClMem nn = upload(nodes);
    std::vector<ClMem> links, firsts;
    parents_on_device(t, nn, links, firsts);
    read(nn, nodes, t.nnodes);
  }

  void voxel_ranges(const std::vector<Box>& boxes, const std::vector<int>& index, const VoxelGrid& grid,
                    std::vector<int>& ranges) override {
    ClMem b = upload(boxes), idx = upload(index), out = alloc(6 * sizeof(int) * index.size());
    run("voxel_ranges", index.size(), b, idx, grid, out, int(index.size()));
    read(out, ranges, 6 * index.size());
  }

  std::unique_ptr<Resident> make_resident(const BodyTables& t, const std::vector<double>& points,
                                          const std::vector<uint8_t>& classes, const std::vector<float>& k,
                                          const CellPieces& pieces) override {
    auto r = std::make_unique<ClResident>();
    r->faces = upload(t.faces);
    r->cell_first = upload(t.cell_first);
    r->points = upload(points);
    r->classes = upload(classes);
    r->k = upload(k);
    r->has_pieces = !pieces.first.empty();
    r->piece_first = upload(pieces.first);
    r->piece_points = upload(pieces.points);
    r->piece_grow = upload(pieces.grow);
    r->nodes = upload(std::vector<Box>(t.nnodes, empty_box()));
    r->motion = alloc(12 * sizeof(double));
    for (size_t L = 0; L < t.links.size(); ++L) {
      r->links.push_back(upload(t.links[L]));
      r->parent_first.push_back(upload(t.parent_first[L]));
    }
    return r;
  }

  void refit(const BodyTables& t, Resident& res, const Motion& m, std::vector<Box>& nodes) override {
    auto& r = static_cast<ClResident&>(res);
    check(clEnqueueWriteBuffer(queue_.get(), r.motion.get(), CL_TRUE, 0, sizeof(double) * 12, m.data(), 0, nullptr,
                               nullptr),
          "clEnqueueWriteBuffer(motion)");
    run("refit_cells", t.ncells, r.faces, int(t.faces.size()), r.cell_first, r.points, r.classes, r.k,
        r.piece_first, r.piece_points, r.piece_grow, r.has_pieces, r.motion, r.nodes, t.ncells);
    for (size_t L = 0; L < t.links.size(); ++L)
      run("build_parents", t.parent_first[L].back(), r.links[L], int(t.links[L].size()), r.parent_first[L], r.nodes,
          t.parent_first[L].back());
    read(r.nodes, nodes, t.nnodes);
  }

  std::unique_ptr<PairTables> hold_pair_tables(const std::vector<Box>& a, const std::vector<Box>& b,
                                               const std::vector<int>& ca, const std::vector<int>& cb) override {
    auto t = std::make_unique<ClPairTables>();
    t->a = upload(a);
    t->b = upload(b);
    t->ca = upload(ca);
    t->cb = upload(cb);
    return t;
  }

  void box_pairs_minmax(const PairTables& held, const std::vector<int>& pairs, std::vector<MinMax>& out) override {
    const auto& t = static_cast<const ClPairTables&>(held);
    const size_t n = pairs.size() / 2;
    if (fault("query")) check(CL_OUT_OF_RESOURCES, "clEnqueueNDRangeKernel(box_pairs_minmax)");  // test hook
    ClMem p = upload(pairs), o = alloc(sizeof(MinMax) * n);
    run("box_pairs_minmax", n, t.a, t.b, p, o, int(n));
    read(o, out, n);
  }

  void expand_pairs(const PairTables& held, const std::vector<int>& pairs, std::vector<int>& out) override {
    const auto& t = static_cast<const ClPairTables&>(held);
    const size_t n = pairs.size() / 2;
    ClMem p = upload(pairs), o = alloc(32 * sizeof(int) * n);
    run("expand_pairs", n, t.ca, t.cb, p, o, int(n));
    read(o, out, 32 * n);
  }

  void point_boxes_minmax(const Box& point, const std::vector<Box>& boxes, const std::vector<int>& index,
                          std::vector<MinMax>& out) override {
    ClMem b = upload(boxes), idx = upload(index), o = alloc(sizeof(MinMax) * index.size());
    run("point_boxes_minmax", index.size(), point, b, idx, o, int(index.size()));
    read(o, out, index.size());
  }


  std::unique_ptr<HeldPatches> hold_patches(const PatchSet& a, const PatchSet& b) override {
    auto t = std::make_unique<ClHeldPatches>();
    t->a = &a; t->b = &b;
    return t;
  }

  void patch_pair_bounds(HeldPatches& held, const std::vector<int>& pairs, const std::vector<double>& floors,
                         const PatchPairArgs& args, std::vector<double>& out) override {
    auto& t = static_cast<ClHeldPatches&>(held);
    const size_t n = pairs.size() / 2;
    if (fault("query")) check(CL_OUT_OF_RESOURCES, "clEnqueueNDRangeKernel(patch_pair_bounds)");  // test hook
    sync(t.ra, t.a->records); sync(t.ea, t.a->ends); sync(t.pa, t.a->points); sync(t.sa, t.a->surfaces);
    sync(t.rb, t.b->records); sync(t.eb, t.b->ends); sync(t.pb, t.b->points); sync(t.sb, t.b->surfaces);
    ClMem p = upload(pairs), f = upload(floors), o = alloc(sizeof(double) * n);
    run("patch_pair_bounds", n, t.ra.mem, t.ea.mem, t.pa.mem, t.sa.mem, t.rb.mem, t.eb.mem, t.pb.mem, t.sb.mem, p, f,
        args, o, int(n));
    read(o, out, n);
  }

  MinMax min_reduce(const std::vector<MinMax>& in) override {
    const size_t groups = std::clamp<size_t>((in.size() + kLocalSize - 1) / kLocalSize, 1, 64);
    ClMem i = upload(in), partial = alloc(sizeof(MinMax) * groups);
    run_sized("min_reduce", groups * kLocalSize, i, int(in.size()), partial, LocalBytes{sizeof(MinMax) * kLocalSize});
    std::vector<MinMax> part;
    read(partial, part, groups);
    return fold_min(part);
  }

  void compact_below(const std::vector<MinMax>& mm, const std::vector<int>& pairs, float cutoff,
                     std::vector<int>& out) override {
    const size_t n = mm.size();
    // The kernel writes the selected pairs in whatever order the atomics give;
    // it also needs their input positions to restore input order, so select indices.
    std::vector<int> index_pairs(2 * n);
    for (size_t i = 0; i < n; ++i) index_pairs[2 * i] = index_pairs[2 * i + 1] = int(i);
    ClMem m = upload(mm), p = upload(index_pairs), o = alloc(2 * sizeof(int) * std::max<size_t>(n, 1));
    ClMem count = upload(std::vector<int>{0});
    run("compact_below", n, m, p, cutoff, o, count, int(n));
    std::vector<int> c, sel;
    read(count, c, 1);
    read(o, sel, 2 * size_t(c[0]));
    std::vector<int> idx;
    for (int k = 0; k < c[0]; ++k) idx.push_back(sel[2 * k]);
    std::sort(idx.begin(), idx.end());
    out.clear();
    for (int i : idx) {
      out.push_back(pairs[2 * i]);
      out.push_back(pairs[2 * i + 1]);
    }
  }

 private:
  // The first launch of a kernel makes PoCL specialise it (0.1-0.2 s each): do
  // that once here, with zero work-items to do, in the one launch shape used.
  void warm() {
    ClMem d = alloc(256);
    const int zero = 0;
    const float f = 0.0f;
    const Box box = empty_box();
    const VoxelGrid grid{};
    run_sized("grid_points", kLocalSize, d, zero, d, d, d, d, d, d, zero);
    run_sized("classify_cells", kLocalSize, d, zero, d, d, d, d, zero);
    run_sized("leaf_cells", kLocalSize, d, zero, d, d, d, d, d, d, d, zero);
    run_sized("refit_cells", kLocalSize, d, zero, d, d, d, d, d, d, d, zero, d, d, zero);
    run_sized("build_parents", kLocalSize, d, zero, d, d, zero);
    run_sized("box_pairs_minmax", kLocalSize, d, d, d, d, zero);
    run_sized("point_boxes_minmax", kLocalSize, box, d, d, d, zero);
    run_sized("expand_pairs", kLocalSize, d, d, d, d, zero);
    run_sized("min_reduce", kLocalSize, d, zero, d, LocalBytes{sizeof(MinMax) * kLocalSize});
    run_sized("compact_below", kLocalSize, d, d, f, d, d, zero);
    run_sized("voxel_ranges", kLocalSize, d, d, grid, d, zero);
    run_sized("patch_pair_bounds", kLocalSize, d, d, d, d, d, d, d, d, d, d, PatchPairArgs{}, d, zero);
  }

  template <class T>
  void sync(GrownBuffer& g, const std::vector<T>& v) {
    const size_t bytes = sizeof(T) * v.size();
    if (!g.mem || bytes > g.capacity) {
      g.capacity = std::max<size_t>(2 * bytes, 4096);
      g.mem = alloc(g.capacity);
      g.synced = 0;
    }
    if (bytes > g.synced)
      check(clEnqueueWriteBuffer(queue_.get(), g.mem.get(), CL_TRUE, g.synced, bytes - g.synced,
                                 reinterpret_cast<const char*>(v.data()) + g.synced, 0, nullptr, nullptr),
            "clEnqueueWriteBuffer(patches)");
    g.synced = bytes;
  }

  void parents_on_device(const BodyTables& t, ClMem& nodes, std::vector<ClMem>& links, std::vector<ClMem>& firsts) {
    for (size_t L = 0; L < t.links.size(); ++L) {
      links.push_back(upload(t.links[L]));
      firsts.push_back(upload(t.parent_first[L]));
      run("build_parents", t.parent_first[L].back(), links.back(), int(t.links[L].size()), firsts.back(), nodes,
          t.parent_first[L].back());
    }
  }

  template <class T>
  ClMem upload(const std::vector<T>& v) {
    cl_int err;
    const size_t bytes = std::max<size_t>(sizeof(T) * v.size(), 1);  // OpenCL refuses empty buffers
    ClMem m(clCreateBuffer(ctx_.get(), CL_MEM_READ_WRITE | (v.empty() ? 0 : CL_MEM_COPY_HOST_PTR), bytes,
                           v.empty() ? nullptr : const_cast<T*>(v.data()), &err));
    if (fault("alloc")) err = CL_MEM_OBJECT_ALLOCATION_FAILURE;  // test hook: the device is out of memory
    check(err, "clCreateBuffer(upload)");
    return m;
  }

  ClMem alloc(size_t bytes) {
    cl_int err;
    ClMem m(clCreateBuffer(ctx_.get(), CL_MEM_READ_WRITE, std::max<size_t>(bytes, 1), nullptr, &err));
    if (fault("alloc")) err = CL_MEM_OBJECT_ALLOCATION_FAILURE;
    check(err, "clCreateBuffer(alloc)");
    return m;
  }

  template <class T>
  void read(const ClMem& m, std::vector<T>& out, size_t count) {
    out.resize(count);
    if (count == 0) return;
    check(clEnqueueReadBuffer(queue_.get(), m.get(), CL_TRUE, 0, sizeof(T) * count, out.data(), 0, nullptr, nullptr),
          "clEnqueueReadBuffer");
  }

  cl_kernel kernel(const char* name) {
    auto it = kernels_.find(name);
    if (it != kernels_.end()) return it->second.get();
    cl_int err;
    ClKernel k(clCreateKernel(program_.get(), name, &err));
    check(err, (std::string("clCreateKernel(") + name + ")").c_str());
    return kernels_.emplace(name, std::move(k)).first->second.get();
  }

  static void set_arg(cl_kernel k, cl_uint i, const ClMem& m) {
    cl_mem h = m.get();
    check(clSetKernelArg(k, i, sizeof(cl_mem), &h), "clSetKernelArg(buffer)");
  }
  static void set_arg(cl_kernel k, cl_uint i, const LocalBytes& l) {
    check(clSetKernelArg(k, i, l.bytes, nullptr), "clSetKernelArg(local)");
  }
  template <class T>
  static void set_arg(cl_kernel k, cl_uint i, const T& v) {
    check(clSetKernelArg(k, i, sizeof(T), &v), "clSetKernelArg(value)");
  }

  // Launches over n work-items (rounded up to the fixed local size) and waits.
  template <class... A>
  void run(const char* name, size_t n, const A&... args) {
    if (n == 0) return;
    run_sized(name, (n + kLocalSize - 1) / kLocalSize * kLocalSize, args...);
  }

  template <class... A>
  void run_sized(const char* name, size_t global, const A&... args) {
    std::lock_guard<std::mutex> lock(mutex_);
    cl_kernel k = kernel(name);
    cl_uint i = 0;
    (set_arg(k, i++, args), ...);
    size_t local = kLocalSize;
    check(clEnqueueNDRangeKernel(queue_.get(), k, 1, nullptr, &global, &local, 0, nullptr, nullptr),
          (std::string("clEnqueueNDRangeKernel(") + name + ")").c_str());
    check(clFinish(queue_.get()), "clFinish");
  }

  cl_device_id device_;
  std::string name_;
  ClContext ctx_;
  ClQueue queue_;
  ClProgram program_;
  std::map<std::string, ClKernel> kernels_;
  std::mutex mutex_;
};

}  // namespace

std::shared_ptr<Backend> make_opencl_backend(cl_platform_id platform, cl_device_id device) {
  return std::make_shared<OpenClBackend>(platform, device);
}

}  // namespace clearance::compute

// The Vision tab (vision_tab.h). A StreamWorker per robot owns that robot's gRPC client and runs
// on its own thread while the tab is visible: it lists the robot's cameras, streams the chosen
// one, decodes each frame into a QImage and keeps the newest with its figures; the tab polls the
// workers on a timer and draws. All Qt widgets stay on the GUI thread; a worker only touches
// QImage (which is fine off it).
#include "pbs/gui/vision_tab.h"

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHideEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollArea>
#include <QScrollBar>
#include <QShowEvent>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

#include "pbs/core/error.h"
#ifdef PBS_HAVE_VISION
#include "pbs/vision/client.h"
#include "pbs/vision/image_codec.h"
#endif

namespace pbs::gui {
namespace {

constexpr int kRobots = 5;
constexpr double kRetryS = 1.0;  // a failed stream tries again after this long

const QColor kTitleColour(20, 60, 120);
const QColor kFailColour(200, 30, 30);

#ifdef PBS_HAVE_VISION

// What a worker streams: the default (the robot's first camera with its detections, if any),
// nothing, or a camera with overlays.
struct Choice {
  enum Kind { kDefault, kOff, kCamera } kind = kDefault;
  std::string camera;
  std::vector<std::string> overlays;
  bool operator==(const Choice& o) const {
    return kind == o.kind && camera == o.camera && overlays == o.overlays;
  }
};

// A depth picture in false colour: near red, far blue, no reading black.
QImage DepthToImage(const vision::Image& img, double unit_m, double min_m, double max_m) {
  QImage out(img.width, img.height, QImage::Format_RGB32);
  if (!(max_m > min_m)) {
    min_m = 0.4;
    max_m = 8;
  }
  if (!(unit_m > 0)) unit_m = 0.001;
  std::array<QRgb, 256> ramp{};
  for (int i = 0; i < 256; ++i)
    ramp[static_cast<std::size_t>(i)] = QColor::fromHsv(i * 240 / 255, 230, 235).rgb();
  for (int y = 0; y < img.height; ++y) {
    auto* row = reinterpret_cast<QRgb*>(out.scanLine(y));
    for (int x = 0; x < img.width; ++x) {
      const std::uint16_t v = img.depth(x, y);
      if (v == 0) {
        row[x] = qRgb(0, 0, 0);
        continue;
      }
      const double t = std::clamp((v * unit_m - min_m) / (max_m - min_m), 0.0, 1.0);
      row[x] = ramp[static_cast<std::size_t>(std::lround(t * 255))];
    }
  }
  return out;
}

QImage ToImage(const vision::Image& img, const vision::CameraInfo* info) {
  switch (img.format) {
    case vision::PixelFormat::kRgb8:
      return QImage(img.pixels.data(), img.width, img.height, img.width * 3, QImage::Format_RGB888)
          .copy();
    case vision::PixelFormat::kGray8:
      return QImage(img.pixels.data(), img.width, img.height, img.width, QImage::Format_Grayscale8)
          .copy();
    case vision::PixelFormat::kDepth16:
      return info ? DepthToImage(img, info->depth_unit_m, info->min_depth_m, info->max_depth_m)
                  : DepthToImage(img, 0.001, 0, 0);
  }
  return {};
}

std::string Summary(const std::vector<vision::Detection>& ds) {
  double ball = -1;
  int teammates = 0, opponents = 0, lines = 0, others = 0;
  for (const vision::Detection& d : ds) switch (d.kind) {
      case vision::DetectionKind::kBall:
        ball = std::max(ball, d.confidence);
        break;
      case vision::DetectionKind::kTeammate:
        ++teammates;
        break;
      case vision::DetectionKind::kOpponent:
        ++opponents;
        break;
      case vision::DetectionKind::kLine:
        ++lines;
        break;
      case vision::DetectionKind::kObstacle:
        ++others;
        break;
    }
  char buf[48];
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : " · ") + s; };
  if (ball >= 0) {
    std::snprintf(buf, sizeof buf, "ball %.2f", ball);
    add(buf);
  }
  if (teammates) add(std::to_string(teammates) + (teammates == 1 ? " teammate" : " teammates"));
  if (opponents) add(std::to_string(opponents) + (opponents == 1 ? " opponent" : " opponents"));
  if (others) add(std::to_string(others) + (others == 1 ? " obstacle" : " obstacles"));
  if (lines) add(std::to_string(lines) + " line points");
  return out.empty() ? "nothing detected" : out;
}

// One robot's stream, on a thread of its own.
class StreamWorker {
 public:
  struct State {
    std::uint64_t serial = 0;  // grows with every change
    std::string endpoint;
    bool listed = false;
    std::vector<vision::CameraInfo> cameras;
    std::string camera;  // what is streamed now (the default resolved)
    std::vector<std::string> overlays;
    bool off = false;
    bool streaming = false, failed = false;
    std::string error;
    int attempts = 0;
    std::uint64_t frames = 0;
    QImage image;
    double fps = 0, latency_ms = 0, rate_hz = 0;
    std::string detections;
    int width = 0, height = 0;
  };

  explicit StreamWorker(int robot) : robot_(robot) {}
  ~StreamWorker() { Stop(); }

  void Start() {
    if (thread_.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = false;
    }
    thread_ = std::thread([this] { Run(); });
  }
  void Stop() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
      if (current_) current_->Cancel();
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    std::lock_guard<std::mutex> lock(mu_);
    state_.streaming = false;
    ++state_.serial;
  }
  void SetEndpoint(const std::string& endpoint) {
    Change([&] {
      if (endpoint_ == endpoint) return false;
      endpoint_ = endpoint;
      state_.endpoint = endpoint;
      return true;
    });
  }
  void SetChoice(const Choice& choice) {
    Change([&] {
      if (choice_ == choice) return false;
      choice_ = choice;
      return true;
    });
  }
  void SetRate(double hz) {
    Change([&] {
      if (rate_hz_ == hz) return false;
      rate_hz_ = hz;
      return true;
    });
  }
  State Take() const {
    std::lock_guard<std::mutex> lock(mu_);
    return state_;
  }
  std::uint64_t serial() const {
    std::lock_guard<std::mutex> lock(mu_);
    return state_.serial;
  }

 private:
  template <class F>
  void Change(F change) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (!change()) return;
      ++generation_;
      if (current_) current_->Cancel();
    }
    wake_.notify_all();
  }

  // Waits until the configuration changes, the worker stops, or `seconds` pass.
  void Pause(std::uint64_t generation, double seconds) {
    std::unique_lock<std::mutex> lock(mu_);
    wake_.wait_for(lock, std::chrono::duration<double>(seconds),
                   [&] { return stop_ || generation_ != generation; });
  }

  void Fail(const std::string& why, std::uint64_t generation) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (generation != generation_) return;
      state_.failed = true;
      state_.streaming = false;
      state_.error = why;
      ++state_.attempts;
      state_.listed = false;  // the robot may come back with other cameras
      ++state_.serial;
    }
    Pause(generation, kRetryS);
  }

  void Run() {
    std::unique_ptr<vision::Client> client;
    std::string client_endpoint;
    while (true) {
      std::string endpoint;
      Choice choice;
      double rate = 10;
      std::uint64_t generation = 0;
      bool listed = false;
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (stop_) return;
        endpoint = endpoint_;
        choice = choice_;
        rate = rate_hz_;
        generation = generation_;
        listed = state_.listed && client_endpoint == endpoint;
      }
      if (endpoint.empty()) {
        Pause(generation, 3600);
        continue;
      }
      if (!client || client_endpoint != endpoint) {
        client = std::make_unique<vision::Client>(endpoint);
        client_endpoint = endpoint;
      }
      std::vector<vision::CameraInfo> cameras;
      if (!listed) {
        try {
          cameras = client->ListCameras(robot_, 2);
        } catch (const Error& e) {
          Fail(e.what(), generation);
          continue;
        }
        std::lock_guard<std::mutex> lock(mu_);
        state_.cameras = cameras;
        state_.listed = true;
        ++state_.serial;
      } else {
        std::lock_guard<std::mutex> lock(mu_);
        cameras = state_.cameras;
      }
      // The default: the first camera, with its detections when it draws them.
      vision::StreamOptions o;
      o.request.robot_id = robot_;
      if (choice.kind == Choice::kDefault && !cameras.empty()) {
        o.request.camera = cameras.front().name;
        for (const vision::OverlayInfo& ov : cameras.front().overlays)
          if (ov.name == "detections") o.request.overlays.push_back(ov.name);
      } else if (choice.kind == Choice::kCamera) {
        o.request.camera = choice.camera;
        o.request.overlays = choice.overlays;
      }
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (generation != generation_) continue;
        state_.camera = o.request.camera;
        state_.overlays = o.request.overlays;
        state_.off = o.request.camera.empty();
        state_.failed = false;
        state_.streaming = false;
        state_.error.clear();
        state_.image = QImage();
        state_.fps = state_.latency_ms = 0;
        state_.detections.clear();
        ++state_.serial;
      }
      if (o.request.camera.empty()) {
        Pause(generation, 3600);
        continue;
      }
      const vision::CameraInfo* info = vision::FindCamera(cameras, o.request.camera);
      o.rate_hz = rate;
      // JPEG for colour pictures (a tenth of PNG's bytes); PNG for the rest: a segmentation
      // must stay black and white, a depth picture is 16-bit.
      if (info && info->format == vision::PixelFormat::kRgb8)
        o.encodings = {vision::Encoding::kJpeg, vision::Encoding::kPng};
      else
        o.encodings = {vision::Encoding::kPng};
      std::unique_ptr<vision::Client::Stream> stream = client->Open(o);
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (generation != generation_ || stop_) continue;
        current_ = stream.get();
      }
      std::deque<double> arrivals, latencies;
      vision::ReceivedFrame f;
      std::string why;
      while (stream->Next(f)) {
        QImage image;
        try {
          image = ToImage(vision::DecodeImage(f.data), info);
        } catch (const Error& e) {
          why =
              endpoint + ": frame " + std::to_string(f.sequence) + " does not decode: " + e.what();
          break;
        }
        const double now = vision::UnixNow();
        arrivals.push_back(now);
        while (arrivals.size() > 2 && arrivals.front() < now - 2) arrivals.pop_front();
        latencies.push_back((now - f.capture_unix_s) * 1000);
        if (latencies.size() > 10) latencies.pop_front();
        double mean = 0;
        for (double l : latencies) mean += l;
        std::lock_guard<std::mutex> lock(mu_);
        if (generation != generation_) break;
        state_.image = image;
        ++state_.frames;
        state_.streaming = true;
        state_.failed = false;
        state_.error.clear();
        state_.attempts = 0;
        state_.fps =
            arrivals.size() >= 2 ? (arrivals.size() - 1) / (arrivals.back() - arrivals.front()) : 0;
        state_.latency_ms = mean / static_cast<double>(latencies.size());
        state_.rate_hz = f.rate_hz;
        state_.detections = Summary(f.detections);
        state_.width = f.width;
        state_.height = f.height;
        ++state_.serial;
      }
      {
        std::lock_guard<std::mutex> lock(mu_);
        current_ = nullptr;
        if (stop_) return;
        if (generation != generation_) continue;
      }
      if (why.empty())
        why = stream->error().empty() ? endpoint + ": the robot ended the stream" : stream->error();
      Fail(why, generation);
    }
  }

  const int robot_;
  std::thread thread_;
  mutable std::mutex mu_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::string endpoint_;
  Choice choice_;
  double rate_hz_ = 10;
  std::uint64_t generation_ = 0;
  vision::Client::Stream* current_ = nullptr;
  State state_;
};

#endif  // PBS_HAVE_VISION

// One robot's picture with its title and status lines; a click fills the tab with it.
class PictureView final : public QWidget {
 public:
  PictureView(int robot, std::function<void(int)> clicked, QWidget* parent)
      : QWidget(parent), robot_(robot), clicked_(std::move(clicked)) {
    setObjectName(QString("vision-view-%1").arg(robot));
    setMinimumSize(120, 100);
    setCursor(Qt::PointingHandCursor);
  }
  void Set(const QString& title, const QString& status, const QString& detail, bool failed,
           const QImage& image, bool selected) {
    title_ = title;
    status_ = status;
    detail_ = detail;
    failed_ = failed;
    image_ = image;
    selected_ = selected;
    update();
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.fillRect(rect(), QColor(28, 30, 34));
    const QFontMetrics fm(font());
    const int line = fm.height() + 2;
    QRect title(0, 0, width(), line + 4);
    p.fillRect(title, selected_ ? QColor(40, 110, 200) : QColor(60, 64, 72));
    p.setPen(Qt::white);
    QFont bold = font();
    bold.setBold(true);
    p.setFont(bold);
    p.drawText(title.adjusted(6, 0, -6, 0), Qt::AlignVCenter | Qt::AlignLeft,
               fm.elidedText(title_, Qt::ElideRight, width() - 12));
    p.setFont(font());
    const QRect bottom(0, height() - 2 * line - 4, width(), 2 * line + 4);
    const QRect area(4, title.bottom() + 4, width() - 8, bottom.top() - title.bottom() - 8);
    if (!image_.isNull() && area.width() > 4 && area.height() > 4) {
      const QSize s = image_.size().scaled(area.size(), Qt::KeepAspectRatio);
      const QRect target(area.left() + (area.width() - s.width()) / 2,
                         area.top() + (area.height() - s.height()) / 2, s.width(), s.height());
      p.setRenderHint(QPainter::SmoothPixmapTransform);
      p.drawImage(target, image_);
      if (failed_) p.fillRect(target, QColor(0, 0, 0, 140));  // the last picture, stale
    }
    if (failed_ || image_.isNull()) {
      p.setPen(failed_ ? QColor(255, 120, 120) : QColor(200, 200, 200));
      p.drawText(area.adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                 failed_ ? detail_ : status_);
    }
    p.setPen(failed_ ? QColor(255, 120, 120) : QColor(220, 220, 220));
    p.drawText(bottom.adjusted(6, 0, -6, -line), Qt::AlignVCenter | Qt::AlignLeft,
               fm.elidedText(status_, Qt::ElideRight, width() - 12));
    p.setPen(QColor(170, 190, 210));
    if (!failed_)
      p.drawText(bottom.adjusted(6, line, -6, 0), Qt::AlignVCenter | Qt::AlignLeft,
                 fm.elidedText(detail_, Qt::ElideRight, width() - 12));
  }
  void mousePressEvent(QMouseEvent* e) override {
    if (e->button() == Qt::LeftButton) clicked_(robot_);
  }

 private:
  int robot_;
  std::function<void(int)> clicked_;
  QString title_, status_, detail_;
  bool failed_ = false, selected_ = false;
  QImage image_;
};

// Lays the five views out in the grid that gives each picture the most room, or one alone.
class ViewGrid final : public QWidget {
 public:
  explicit ViewGrid(QWidget* parent) : QWidget(parent) {}
  std::array<PictureView*, kRobots> views{};
  int filled = 0;
  double aspect = 1;  // width / height of a picture, title and status lines left aside
  void Relayout() {
    if (!views[0]) return;
    const int w = width(), h = height();
    if (filled > 0) {
      for (int i = 0; i < kRobots; ++i)
        views[static_cast<std::size_t>(i)]->setVisible(i + 1 == filled);
      views[static_cast<std::size_t>(filled - 1)]->setGeometry(0, 0, w, h);
      return;
    }
    const int extra = 3 * (fontMetrics().height() + 2) + 16;  // title and two status lines
    int best_cols = kRobots;
    double best = 0;
    for (int cols = 1; cols <= kRobots; ++cols) {
      const int rows = (kRobots + cols - 1) / cols;
      const double cw = static_cast<double>(w) / cols, ch = static_cast<double>(h) / rows - extra;
      const double scale = std::min(cw / aspect, ch);
      if (scale > best) {
        best = scale;
        best_cols = cols;
      }
    }
    const int rows = (kRobots + best_cols - 1) / best_cols;
    const int cw = w / best_cols, ch = h / rows;
    for (int i = 0; i < kRobots; ++i) {
      PictureView* v = views[static_cast<std::size_t>(i)];
      v->setVisible(true);
      v->setGeometry((i % best_cols) * cw + 2, (i / best_cols) * ch + 2, cw - 4, ch - 4);
    }
  }

 protected:
  void resizeEvent(QResizeEvent*) override { Relayout(); }
};

QString Label(const std::string& camera, const std::vector<std::string>& overlays) {
  QString s = QString::fromStdString(camera);
  for (const std::string& o : overlays) s += " + " + QString::fromStdString(o);
  return s;
}

#ifdef PBS_HAVE_VISION
// The lines under a view's picture: what it does now, and the detections or why it failed.
std::pair<QString, QString> StatusOf(const StreamWorker::State& s, const QString& note) {
  if (s.endpoint.empty()) return {QObject::tr("no cameras"), note};
  if (s.failed)
    return {QObject::tr("failed, retrying (attempt %1)").arg(s.attempts),
            QString::fromStdString(s.error)};
  if (s.off) return {QObject::tr("off"), {}};
  if (!s.streaming)
    return {QObject::tr("connecting to %1 ...").arg(QString::fromStdString(s.endpoint)), {}};
  return {QString("%1 fps · %2 ms · %3x%4")
              .arg(s.fps, 0, 'f', 1)
              .arg(s.latency_ms, 0, 'f', 0)
              .arg(s.width)
              .arg(s.height),
          QString::fromStdString(s.detections)};
}
#endif

}  // namespace

struct VisionTab::Impl {
  QLabel* note = nullptr;
  QDoubleSpinBox* rate = nullptr;
  std::array<QComboBox*, kRobots> selectors{};
  ViewGrid* grid = nullptr;
  QTimer* timer = nullptr;
  std::array<QString, kRobots> endpoints{};
  QString vision_note;
  std::array<std::uint64_t, kRobots> shown_serial{};
  std::array<QStringList, kRobots> listed{};  // the cameras each selector was filled from
#ifdef PBS_HAVE_VISION
  std::array<std::unique_ptr<StreamWorker>, kRobots> workers;
#endif
};

VisionTab::VisionTab(Controller& c, QWidget* parent)
    : Tab(c, parent), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  // The selectors scroll sideways in a narrow window rather than widen it.
  auto* bar_widget = new QWidget(this);
  auto* bar = new QHBoxLayout(bar_widget);
  bar->setContentsMargins(0, 0, 0, 0);
  bar->setSpacing(6);
  for (int i = 0; i < kRobots; ++i) {
    auto* label = new QLabel(tr("Robot %1").arg(i + 1), this);
    label->setStyleSheet("font-weight: bold");
    bar->addWidget(label);
    auto* combo = new QComboBox(this);
    combo->setObjectName(QString("vision-select-%1").arg(i + 1));
    combo->setFocusPolicy(Qt::NoFocus);
    combo->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    combo->addItem(tr("(no cameras yet)"));
    combo->setEnabled(false);
    m.selectors[static_cast<std::size_t>(i)] = combo;
    bar->addWidget(combo);
    bar->addSpacing(8);
    connect(combo, &QComboBox::activated, this, [this, i, combo](int index) {
      const QStringList d = combo->itemData(index).toStringList();
      if (d.isEmpty()) return;
      Choose(i + 1, d.front() == "-" ? QString() : d.front(), d.mid(1));
    });
  }
  bar->addStretch(1);
  bar->addWidget(new QLabel(tr("rate"), this));
  m.rate = new QDoubleSpinBox(this);
  m.rate->setObjectName("vision-rate");
  m.rate->setRange(1, 30);
  m.rate->setDecimals(0);
  m.rate->setValue(10);
  m.rate->setSuffix(" Hz");
  m.rate->setFocusPolicy(Qt::ClickFocus);
  m.rate->setToolTip(tr("Frames a second every stream asks for (a camera may send fewer)"));
  bar->addWidget(m.rate);
  connect(m.rate, &QDoubleSpinBox::valueChanged, this, [this](double v) { SetRate(v); });
  auto* bar_scroll = new QScrollArea(this);
  bar_scroll->setWidget(bar_widget);
  bar_scroll->setWidgetResizable(true);
  bar_scroll->setFrameShape(QFrame::NoFrame);
  bar_scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  bar_scroll->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  bar_scroll->setFixedHeight(bar_widget->sizeHint().height() +
                             bar_scroll->horizontalScrollBar()->sizeHint().height());
  layout->addWidget(bar_scroll);
  m.note = new QLabel(this);
  m.note->setObjectName("vision-note");
  m.note->setWordWrap(true);
  layout->addWidget(m.note);
  m.grid = new ViewGrid(this);
  for (int i = 0; i < kRobots; ++i)
    m.grid->views[static_cast<std::size_t>(i)] = new PictureView(
        i + 1, [this](int robot) { SetFilled(filled() == robot ? 0 : robot); }, m.grid);
  layout->addWidget(m.grid, 1);
  m.timer = new QTimer(this);
  connect(m.timer, &QTimer::timeout, this, &VisionTab::Poll);
  connect(&c, &Controller::selectionChanged, this, [this] {
    impl_->shown_serial.fill(0);
    Poll();
  });
#ifdef PBS_HAVE_VISION
  for (int i = 0; i < kRobots; ++i)
    m.workers[static_cast<std::size_t>(i)] = std::make_unique<StreamWorker>(i + 1);
#else
  m.vision_note = tr("This build has no vision client: ") + PBS_VISION_MISSING +
                  tr(" were not found when it was configured (docs/vision.md).");
#endif
  m.note->setText(m.vision_note);
}

VisionTab::~VisionTab() {
#ifdef PBS_HAVE_VISION
  for (auto& w : impl_->workers) w->Stop();
#endif
}

void VisionTab::ShowFrame(const std::shared_ptr<const Frame>& f) {
  Impl& m = *impl_;
  QString note = QString::fromStdString(f->vision_note);
  QStringList where;
  for (int i = 0; i < kRobots; ++i) {
    const QString e = QString::fromStdString(f->vision[static_cast<std::size_t>(i)]);
    if (!e.isEmpty() && !where.contains(e)) where << e;
    if (e == m.endpoints[static_cast<std::size_t>(i)]) continue;
    m.endpoints[static_cast<std::size_t>(i)] = e;
#ifdef PBS_HAVE_VISION
    m.workers[static_cast<std::size_t>(i)]->SetEndpoint(e.toStdString());
#endif
  }
#ifdef PBS_HAVE_VISION
  if (!where.isEmpty())
    note = tr("cameras at %1").arg(where.join(", ")) + (note.isEmpty() ? "" : "; " + note);
#else
  note = m.vision_note;
#endif
  if (note != m.note->text()) m.note->setText(note);
}

void VisionTab::showEvent(QShowEvent* event) {
  Tab::showEvent(event);
  if (auto f = controller_.frame()) ShowFrame(f);
#ifdef PBS_HAVE_VISION
  for (auto& w : impl_->workers) w->Start();
#endif
  impl_->timer->start(33);
  Poll();
}

void VisionTab::hideEvent(QHideEvent* event) {
  Tab::hideEvent(event);
  impl_->timer->stop();
#ifdef PBS_HAVE_VISION
  // Nobody watches: the streams end, and the robots render nothing for us.
  for (auto& w : impl_->workers) w->Stop();
#endif
  Poll();
}

void VisionTab::Poll() {
#ifdef PBS_HAVE_VISION
  Impl& m = *impl_;
  double aspect = 0;
  for (int i = 0; i < kRobots; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    StreamWorker& w = *m.workers[k];
    if (w.serial() == m.shown_serial[k]) continue;
    const StreamWorker::State s = w.Take();
    m.shown_serial[k] = s.serial;
    // The selector: "off", then each camera alone and with each of its overlays (and all).
    QStringList names;
    for (const auto& c : s.cameras) names << QString::fromStdString(c.name);
    QComboBox* combo = m.selectors[k];
    if (s.listed && names != m.listed[k]) {
      m.listed[k] = names;
      combo->blockSignals(true);
      combo->clear();
      combo->addItem(tr("off"), QStringList{"-"});
      for (const auto& c : s.cameras) {
        const QString name = QString::fromStdString(c.name);
        combo->addItem(name, QStringList{name});
        combo->setItemData(combo->count() - 1, QString::fromStdString(c.description),
                           Qt::ToolTipRole);
        for (const auto& o : c.overlays) {
          combo->addItem(Label(c.name, {o.name}),
                         QStringList{name, QString::fromStdString(o.name)});
          combo->setItemData(combo->count() - 1, QString::fromStdString(o.description),
                             Qt::ToolTipRole);
        }
        if (c.overlays.size() > 1) {
          QStringList all{name};
          std::vector<std::string> names_all;
          for (const auto& o : c.overlays) {
            all << QString::fromStdString(o.name);
            names_all.push_back(o.name);
          }
          combo->addItem(Label(c.name, names_all), all);
        }
      }
      combo->setEnabled(true);
      combo->blockSignals(false);
    }
    if (s.listed) {
      QStringList want{s.off ? "-" : QString::fromStdString(s.camera)};
      for (const auto& o : s.overlays) want << QString::fromStdString(o);
      const int index = combo->findData(want);
      if (index >= 0 && index != combo->currentIndex()) {
        combo->blockSignals(true);
        combo->setCurrentIndex(index);
        combo->blockSignals(false);
      }
    } else if (combo->isEnabled() && s.failed) {
      combo->setToolTip(QString::fromStdString(s.error));
    }
    const QString title = tr("Robot %1").arg(i + 1) +
                          (s.camera.empty() ? QString() : " · " + Label(s.camera, s.overlays));
    const auto [status, detail] = StatusOf(s, m.note->text());
    PictureView* v = m.grid->views[k];
    v->Set(title, status, detail, s.failed, s.image, controller_.selected_robot() == i + 1);
    v->setToolTip(s.failed ? QString::fromStdString(s.error) : QString::fromStdString(s.endpoint));
    if (!s.image.isNull() && aspect == 0)
      aspect = static_cast<double>(s.image.width()) / s.image.height();
  }
  if (aspect > 0 && std::abs(aspect - m.grid->aspect) > 0.01) {
    m.grid->aspect = aspect;
    m.grid->Relayout();
  }
#else
  for (int i = 0; i < kRobots; ++i)
    impl_->grid->views[static_cast<std::size_t>(i)]->Set(
        tr("Robot %1").arg(i + 1), tr("no cameras"), impl_->vision_note, true, QImage(), false);
#endif
}

void VisionTab::WaitForContent(int timeout_ms) {
#ifdef PBS_HAVE_VISION
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (std::chrono::steady_clock::now() < until) {
    QApplication::processEvents();
    bool ready = true;
    for (int i = 0; i < kRobots; ++i) {
      const StreamWorker::State s = impl_->workers[static_cast<std::size_t>(i)]->Take();
      if (s.endpoint.empty() || s.off || s.failed) continue;
      ready = ready && !s.image.isNull();
    }
    if (ready) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
#else
  (void)timeout_ms;
#endif
  impl_->shown_serial.fill(0);
  Poll();
}

VisionTab::View VisionTab::view(int robot_id) const {
  View v;
  if (robot_id < 1 || robot_id > kRobots) return v;
  const std::size_t k = static_cast<std::size_t>(robot_id - 1);
  v.endpoint = impl_->endpoints[k];
#ifdef PBS_HAVE_VISION
  const StreamWorker::State s = impl_->workers[k]->Take();
  v.camera = QString::fromStdString(s.camera);
  for (const auto& o : s.overlays) v.overlays << QString::fromStdString(o);
  for (const auto& c : s.cameras) v.cameras << QString::fromStdString(c.name);
  v.streaming = s.streaming;
  v.failed = s.failed;
  v.error = QString::fromStdString(s.error);
  v.attempts = s.attempts;
  v.frames = s.frames;
  v.fps = s.fps;
  v.latency_ms = s.latency_ms;
  v.image = s.image;
  v.status = StatusOf(s, impl_->note->text()).first;
#endif
  return v;
}

void VisionTab::Choose(int robot_id, const QString& camera, const QStringList& overlays) {
  if (robot_id < 1 || robot_id > kRobots) return;
#ifdef PBS_HAVE_VISION
  Choice c;
  c.kind = camera.isEmpty() ? Choice::kOff : Choice::kCamera;
  c.camera = camera.toStdString();
  for (const QString& o : overlays) c.overlays.push_back(o.toStdString());
  impl_->workers[static_cast<std::size_t>(robot_id - 1)]->SetChoice(c);
#else
  (void)camera;
  (void)overlays;
#endif
}

void VisionTab::SetRate(double hz) {
  if (impl_->rate->value() != hz) impl_->rate->setValue(hz);
#ifdef PBS_HAVE_VISION
  for (auto& w : impl_->workers) w->SetRate(impl_->rate->value());
#endif
}

double VisionTab::rate() const {
  return impl_->rate->value();
}

int VisionTab::filled() const {
  return impl_->grid->filled;
}

void VisionTab::SetFilled(int robot_id) {
  impl_->grid->filled = robot_id >= 1 && robot_id <= kRobots ? robot_id : 0;
  impl_->grid->Relayout();
}

QString VisionTab::note() const {
  return impl_->note->text();
}

Tab* MakeVisionTab(Controller& controller) {
  return new VisionTab(controller);
}

}  // namespace pbs::gui

#include "camera_image.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace rrr {

CameraImageView::CameraImageView(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

QImage CameraImageView::toImage(const vision::Image& frame) {
    if (frame.empty()) return {};
    const QImage::Format format = frame.format() == vision::PixelFormat::Grey8 ? QImage::Format_Grayscale8 : QImage::Format_BGR888;
    return QImage(frame.data(), frame.width(), frame.height(), static_cast<qsizetype>(frame.stride()), format).copy();
}

void CameraImageView::setFrame(const CameraFrame* frame, const vision::CameraSetup* setup) {
    m_outlines.clear();
    m_base = m_platform = 0;
    m_image = frame ? toImage(frame->image) : QImage();
    if (frame) {
        std::set<int> base, platform;
        if (setup) {
            for (const auto& m : setup->baseMarkers) base.insert(m.id);
            for (const auto& m : setup->platformMarkers) platform.insert(m.id);
        }
        for (const vision::DetectedMarker& d : frame->measurement.markers) {
            Outline o;
            o.id = d.id;
            for (const Eigen::Vector2d& c : d.corners) o.corners << QPointF(c.x(), c.y());
            if (base.count(d.id)) {
                o.colour = baseColour();
                ++m_base;
            } else if (platform.count(d.id)) {
                o.colour = platformColour();
                ++m_platform;
            } else {
                o.colour = QColor(0x9c, 0xa3, 0xaf);
            }
            m_outlines.push_back(std::move(o));
        }
    }
    update();
}

int CameraImageView::heightForWidth(int width) const {
    if (m_image.isNull() || m_image.width() == 0) return width * 9 / 16;
    return width * m_image.height() / m_image.width();
}

void CameraImageView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(0x1f, 0x29, 0x37));
    if (m_image.isNull()) {
        p.setPen(QColor(0xd1, 0xd5, 0xdb));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("No frame: choose a setup and a source, then Start."));
        return;
    }
    const QSizeF fitted = QSizeF(m_image.size()).scaled(QSizeF(size()), Qt::KeepAspectRatio);
    const QRectF target(QPointF((width() - fitted.width()) / 2, (height() - fitted.height()) / 2), fitted);
    p.setRenderHint(QPainter::SmoothPixmapTransform, true);
    p.drawImage(target, m_image);
    const double s = fitted.width() / m_image.width();
    // Pixel centres: OpenCV's (0, 0) is the middle of the first pixel.
    const auto at = [&](const QPointF& c) { return target.topLeft() + (c + QPointF(0.5, 0.5)) * s; };
    p.setRenderHint(QPainter::Antialiasing, true);
    QFont font = p.font();
    font.setBold(true);
    font.setPixelSize(12);
    p.setFont(font);
    for (const Outline& o : m_outlines) {
        QPolygonF poly;
        for (const QPointF& c : o.corners) poly << at(c);
        p.setPen(QPen(o.colour, 2.0));
        p.setBrush(Qt::NoBrush);
        p.drawPolygon(poly);
        p.setBrush(o.colour);
        p.drawEllipse(poly[0], 3.0, 3.0);
        QPointF centre;
        for (const QPointF& c : poly) centre += c / 4.0;
        QPainterPath text;
        const QString id = QString::number(o.id);
        text.addText(centre - QPointF(p.fontMetrics().horizontalAdvance(id) / 2.0, -4), font, id);
        p.setPen(QPen(Qt::white, 3.0));
        p.setBrush(Qt::NoBrush);
        p.drawPath(text);
        p.setPen(Qt::NoPen);
        p.setBrush(o.colour.darker(130));
        p.drawPath(text);
    }
}

}  // namespace rrr

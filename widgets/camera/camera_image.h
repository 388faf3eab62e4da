#pragma once
//! The Camera dock's picture: the latest frame scaled to fit (aspect kept), each detected
//! marker outlined with its id: base markers blue, platform markers orange, markers the
//! setup does not know grey; corner 0 (the marker's top-left) is marked with a dot.

#include "camera_worker.h"

#include <QImage>
#include <QWidget>

#include <set>

namespace rrr {

class CameraImageView : public QWidget {
    Q_OBJECT
public:
    explicit CameraImageView(QWidget* parent = nullptr);

    //! Shows `frame`, its markers sorted by the ids of `setup` (either may be null: nothing).
    void setFrame(const CameraFrame* frame, const vision::CameraSetup* setup);
    //! The frame as shown (without outlines); null before the first one.
    const QImage& image() const { return m_image; }
    //! Markers drawn, by kind.
    int baseMarkersShown() const { return m_base; }
    int platformMarkersShown() const { return m_platform; }

    static QColor baseColour() { return {0x25, 0x63, 0xeb}; }
    static QColor platformColour() { return {0xea, 0x58, 0x0c}; }

    //! An 8-bit grey or BGR frame as a QImage (deep copy).
    static QImage toImage(const vision::Image& frame);

    QSize sizeHint() const override { return {480, 270}; }
    QSize minimumSizeHint() const override { return {240, 135}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    struct Outline {
        int id = 0;
        QPolygonF corners;  // image pixels
        QColor colour;
    };
    QImage m_image;
    std::vector<Outline> m_outlines;
    int m_base = 0, m_platform = 0;
};

}  // namespace rrr

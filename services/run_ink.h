#pragma once
//! The ink of a studio path run, drawn where the machine reports it went: from the run's
//! start to its end, each reported pose of the tool point goes into the ink with the pen as
//! the machine set it (a stroke starts and ends exactly where the machine stood when the pen
//! moved). A path edited during the run stops the recording: the ink would no longer be the
//! path's. QtCore over the run and the documents, no widgets.

#include <QObject>

namespace rrr {

class InkModel;
class PathModel;
class PausedRun;

class RunInk : public QObject {
    Q_OBJECT
public:
    //! Records the runs of `run` over `path` into `ink`; owns none of them.
    RunInk(PausedRun* run, PathModel* path, InkModel* ink, QObject* parent = nullptr);

    //! A run is being recorded.
    bool recording() const { return m_recording; }

private:
    void begin();
    void end();
    void machineMoved();
    void watchPen();

    PausedRun* m_run;
    PathModel* m_path;
    InkModel* m_ink;
    bool m_recording = false;
};

}  // namespace rrr

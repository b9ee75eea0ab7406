/*---------------------------------------------------------------------------*\
Description
    gf::RenderSideViewsCase (see RenderSideViewsCase.hpp): the stage as the steps
    of gf::sideViewRun::SequenceRun (SideViewRun.hpp), with the staging
    folders removed on any error once they exist.
\*---------------------------------------------------------------------------*/
#include "imaging/RenderSideViewsCase.hpp"

#include "imaging/SideViewRun.hpp"

namespace gf
{

RenderSideViewsCase::RenderSideViewsCase(CaseTree tree)
:
    tree_(std::move(tree))
{}


RenderSideViewsCase::Summary RenderSideViewsCase::run(const Progress::Sink& sink) const
{
    sideViewRun::SequenceRun r(tree_, viewNames_, forceTruth_);
    r.readCamera();
    r.selectFrames();
    r.resolveFieldOfView();
    try
    {
        r.makeStagingFolders();
        r.renderImages(sink);
        r.writeTables();
        r.commitViews();
    }
    catch (...)
    {
        r.removeStaging();
        throw;
    }
    return r.finish();
}

} // namespace gf

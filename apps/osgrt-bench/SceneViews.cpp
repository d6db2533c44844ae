#include "SceneViews.h"

#include "cli/CommandLineValues.h"

#include <fstream>
#include <sstream>

namespace osgrt::bench
{

bool readSceneViews(const std::string& file, std::map<std::string, SceneView>& views,
                    std::string& error)
{
    std::ifstream in(file);
    if (!in)
    {
        error = "cannot read the scene views '" + file + "'";
        return false;
    }
    std::string line;
    for (int number = 1; std::getline(in, line); ++number)
    {
        std::istringstream words(line);
        std::string scene, camera, extra;
        if (!(words >> scene) || scene[0] == '#') continue;
        const std::string where = file + ":" + std::to_string(number) + ": ";
        if (!(words >> camera) || (words >> extra))
        {
            error = where + "expected 'SCENE ex,ey,ez,cx,cy,cz,ux,uy,uz'";
            return false;
        }
        SceneView view;
        std::string cameraError;
        if (!cli::parseCameraVectors(camera, view.eye, view.center, view.up, cameraError))
        {
            error = where + cameraError;
            return false;
        }
        view.text = camera;
        views[scene] = view;
    }
    return true;
}

} // namespace osgrt::bench

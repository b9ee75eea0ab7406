#include "caseTree/VtkWriter.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/CaseTree.hpp"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <iomanip>
#include <regex>
#include <sstream>

namespace gf
{

namespace
{

vtkSmartPointer<vtkFloatArray> makeArray(const std::string& name, const std::vector<float>& values,
                                         int components)
{
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName(name.c_str());
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()/components));
    std::copy(values.begin(), values.end(), array->GetPointer(0));
    return array;
}

using NamedArrays = std::vector<std::pair<std::string, std::vector<float>>>;

void addArrays(vtkPointData* pointData, const NamedArrays& scalars, const NamedArrays& vectors)
{
    for (const auto& [name, values] : scalars)
    {
        pointData->AddArray(makeArray(name, values, 1));
    }
    for (const auto& [name, values] : vectors)
    {
        pointData->AddArray(makeArray(name, values, 3));
    }
}

//- (x0 y0 z0 x1 y1 z1 ...); `y` may be empty for vectors in the x-z plane
std::vector<float> interleave(const std::vector<float>& x, const std::vector<float>& y,
                              const std::vector<float>& z)
{
    std::vector<float> xyz(3*x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        xyz[3*i] = x[i];
        xyz[3*i + 1] = y.empty() ? 0.0f : y[i];
        xyz[3*i + 2] = z[i];
    }
    return xyz;
}

template<class Writer>
void writeAtomically(Writer* writer, const std::filesystem::path& path)
{
    if (!path.parent_path().empty())
    {
        std::filesystem::create_directories(path.parent_path());
    }
    const std::filesystem::path temp = temporaryPathFor(path);
    writer->SetFileName(temp.string().c_str());
    writer->SetDataModeToBinary();
    writer->SetCompressorTypeToZLib();
    if (writer->Write() != 1)
    {
        std::error_code ec;
        std::filesystem::remove(temp, ec);
        throw Error("VTK could not write the file").at(path.string());
    }
    commitTemporary(temp, path);
}

} // namespace


VtiImage::VtiImage(int nx, int nz, std::array<double, 2> origin, std::array<double, 2> spacing)
:
    nx_(nx), nz_(nz), origin_(origin), spacing_(spacing)
{
    if (nx <= 0 || nz <= 0)
    {
        throw Error("image data needs at least one point in each direction");
    }
}

void VtiImage::addField(const std::string& name, const std::vector<float>& values)
{
    if (values.size() != static_cast<std::size_t>(nx_)*nz_)
    {
        throw Error("field '" + name + "' has " + std::to_string(values.size()) + " values for a "
                    + std::to_string(nx_) + "x" + std::to_string(nz_) + " image");
    }
    scalars_.emplace_back(name, values);
}

void VtiImage::addVectorField(const std::string& name, const std::vector<float>& x,
                              const std::vector<float>& z)
{
    const std::size_t n = static_cast<std::size_t>(nx_)*nz_;
    if (x.size() != n || z.size() != n)
    {
        throw Error("vector field '" + name + "' does not match the image size");
    }
    vectors_.emplace_back(name, interleave(x, {}, z));
}

void VtiImage::write(const std::filesystem::path& path) const
{
    vtkNew<vtkImageData> image;
    // the image lies in the x-z plane: VTK's second axis is z, third is the single y layer
    image->SetDimensions(nx_, nz_, 1);
    image->SetOrigin(origin_[0], origin_[1], 0.0);
    image->SetSpacing(spacing_[0], spacing_[1], 1.0);
    addArrays(image->GetPointData(), scalars_, vectors_);
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(image);
    writeAtomically(writer.GetPointer(), path);
}


void VtpParticles::setPoints(const std::vector<float>& x, const std::vector<float>& y,
                             const std::vector<float>& z)
{
    if (x.size() != y.size() || x.size() != z.size())
    {
        throw Error("particle coordinates have different lengths");
    }
    points_ = interleave(x, y, z);
}

void VtpParticles::addField(const std::string& name, const std::vector<float>& values)
{
    if (3*values.size() != points_.size())
    {
        throw Error("particle field '" + name + "' does not match the number of particles");
    }
    scalars_.emplace_back(name, values);
}

void VtpParticles::addVectorField(const std::string& name, const std::vector<float>& x,
                                  const std::vector<float>& y, const std::vector<float>& z)
{
    if (3*x.size() != points_.size() || y.size() != x.size() || z.size() != x.size())
    {
        throw Error("particle vector field '" + name + "' does not match the number of particles");
    }
    vectors_.emplace_back(name, interleave(x, y, z));
}

void VtpParticles::write(const std::filesystem::path& path) const
{
    const vtkIdType n = static_cast<vtkIdType>(points_.size()/3);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
        points->SetPoint(i, points_[3*i], points_[3*i + 1], points_[3*i + 2]);
    }
    vtkNew<vtkCellArray> vertices;
    for (vtkIdType i = 0; i < n; ++i)
    {
        vertices->InsertNextCell(1, &i);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetVerts(vertices);
    addArrays(poly->GetPointData(), scalars_, vectors_);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(poly);
    writeAtomically(writer.GetPointer(), path);
}


void writePvd(const std::filesystem::path& path,
              const std::vector<std::pair<double, std::string>>& timesAndFiles)
{
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n";
    out << std::setprecision(10);
    for (const auto& [time, file] : timesAndFiles)
    {
        out << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\""
            << file << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
    atomicWriteText(path, out.str());
}

std::vector<std::pair<double, std::string>> readPvd(const std::filesystem::path& path)
{
    const std::string text = readTextFile(path);
    std::vector<std::pair<double, std::string>> entries;
    const std::regex dataSet("<DataSet\\b([^>]*)>");
    const std::regex timestep("timestep\\s*=\\s*\"([^\"]*)\"");
    const std::regex file("file\\s*=\\s*\"([^\"]*)\"");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), dataSet); it != std::sregex_iterator(); ++it)
    {
        const std::string attributes = (*it)[1];
        std::smatch t, f;
        if (!std::regex_search(attributes, t, timestep) || !std::regex_search(attributes, f, file))
        {
            throw Error("DataSet without timestep or file").at(path.string());
        }
        try
        {
            entries.emplace_back(std::stod(t[1]), f[1]);
        }
        catch (const std::exception&)
        {
            throw Error("DataSet timestep '" + std::string(t[1]) + "' is not a number").at(path.string());
        }
    }
    return entries;
}


std::vector<float> readVtiField(const std::filesystem::path& path, const std::string& name,
                                int* nx, int* nz, int component)
{
    if (!std::filesystem::exists(path))
    {
        throw Error("file does not exist").at(path.string());
    }
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.string().c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    if (!image || reader->GetErrorCode() != 0)
    {
        throw Error("not a readable VTK image data file").at(path.string());
    }
    int dims[3];
    image->GetDimensions(dims);
    if (nx) *nx = dims[0];
    if (nz) *nz = dims[1];
    vtkDataArray* array = image->GetPointData()->GetArray(name.c_str());
    if (!array)
    {
        throw Error("no point array '" + name + "'").at(path.string());
    }
    const int components = array->GetNumberOfComponents();
    if (component >= components)
    {
        throw Error("array '" + name + "' has no component " + std::to_string(component)).at(path.string());
    }
    std::vector<float> values(static_cast<std::size_t>(array->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
        values[i] = static_cast<float>(array->GetComponent(i, component < 0 ? 0 : component));
    }
    return values;
}

} // namespace gf


namespace gf
{

const std::vector<float>& VtiData::field(const std::string& name) const
{
    const auto it = arrays.find(name);
    if (it == arrays.end())
    {
        throw Error("no point array '" + name + "'").at(file);
    }
    return it->second;
}

VtiData readVti(const std::filesystem::path& path)
{
    if (!std::filesystem::exists(path))
    {
        throw Error("file does not exist").at(path.string());
    }
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.string().c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int dims[3] = {0, 0, 0};
    if (image) image->GetDimensions(dims);
    if (!image || reader->GetErrorCode() != 0 || dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
    {
        throw Error("not a readable VTK image data file").at(path.string());
    }
    const int zAxis = (dims[1] == 1 && dims[2] > 1) ? 2 : 1;
    double origin[3], spacing[3];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    int extent[6];
    image->GetExtent(extent);
    VtiData data;
    data.file = path.string();
    data.nx = dims[0];
    data.nz = dims[zAxis];
    data.origin = {origin[0] + extent[0]*spacing[0], origin[zAxis] + extent[2*zAxis]*spacing[zAxis]};
    data.spacing = {spacing[0], spacing[zAxis]};
    vtkPointData* points = image->GetPointData();
    for (int a = 0; a < points->GetNumberOfArrays(); ++a)
    {
        vtkDataArray* array = points->GetArray(a);
        if (!array || !array->GetName()) continue;
        const int components = array->GetNumberOfComponents();
        const vtkIdType n = array->GetNumberOfTuples();
        for (int c = 0; c < components; ++c)
        {
            std::vector<float> values(static_cast<std::size_t>(n));
            for (vtkIdType i = 0; i < n; ++i)
            {
                values[i] = static_cast<float>(array->GetComponent(i, c));
            }
            const std::string name = components == 1 ? std::string(array->GetName())
                                   : std::string(array->GetName()) + "_" + std::to_string(c);
            data.arrays[name] = std::move(values);
        }
    }
    return data;
}

} // namespace gf

#pragma once
// A headless OpenGL 4.5 core context through EGL: the NVIDIA/Mesa device platform when a GPU is
// present, else Mesa's surfaceless platform (llvmpipe). Used by the CLI, the bench and GPU tests.
#include <memory>
#include <string>

namespace ves {

class EglContext {
public:
    // Creates and makes current a context. Throws std::runtime_error naming what is missing
    // (EGL, the platform, GL 4.5 core).
    EglContext();
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    std::string rendererName() const;

private:
    void release();

    void* m_display = nullptr;
    void* m_context = nullptr;
};

} // namespace ves

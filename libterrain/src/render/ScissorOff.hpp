#pragma once

#include "gl/Gl.hpp"

namespace terrain::detail {

// Turns the scissor test off for its lifetime and back on after if it was: for a copy or a clear
// meant for a whole target whatever scissor the caller has on (the warm-up draws scissored to a
// pixel). Mesa does a scissored blit or clear by drawing, with programs it compiles for that
// alone; an unscissored one of the whole target is a copy or fill of memory.
class ScissorOff {
public:
    ScissorOff()
        : m_wasOn(glIsEnabled(GL_SCISSOR_TEST) == GL_TRUE) {
        glDisable(GL_SCISSOR_TEST);
    }
    ~ScissorOff() {
        if (m_wasOn) {
            glEnable(GL_SCISSOR_TEST);
        }
    }
    ScissorOff(const ScissorOff&) = delete;
    ScissorOff& operator=(const ScissorOff&) = delete;

private:
    bool m_wasOn;
};

} // namespace terrain::detail

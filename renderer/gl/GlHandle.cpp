#include "GlHandle.h"

namespace lucent::gl {
void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }

GlHandle<deleteFramebuffer> createFramebuffer()
{
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    return GlHandle<deleteFramebuffer>(id);
}
void deleteProgram(GLuint id)
{
    // A program deleted while current stays in use under a name that no longer exists: a pass
    // that saved GL_CURRENT_PROGRAM to restore it later (CullPass, HiZPass) would hand that name
    // back to glUseProgram (GL_INVALID_VALUE). So the current program is let go first.
    GLint current = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    if (GLuint(current) == id)
        glUseProgram(0);
    glDeleteProgram(id);
}
void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
void deleteSampler(GLuint id) { glDeleteSamplers(1, &id); }
} // namespace lucent::gl

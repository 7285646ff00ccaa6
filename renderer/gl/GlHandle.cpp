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
void deleteProgram(GLuint id) { glDeleteProgram(id); }
void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
void deleteSampler(GLuint id) { glDeleteSamplers(1, &id); }
} // namespace lucent::gl

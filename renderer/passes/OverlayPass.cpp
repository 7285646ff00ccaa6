#include "OverlayPass.h"

#include "DrawList.h"

namespace lucent {

OverlayPass::OverlayPass(const std::filesystem::path& root)
    : m_highlight(gl::Program::graphics(root, "mesh.vert", "highlight.frag")),
      m_lines(gl::Program::graphics(root, "lines.vert", "lines.frag"))
{
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    glEnableVertexArrayAttrib(vao, 0);
    glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(OverlayVertex, position));
    glVertexArrayAttribBinding(vao, 0, 0);
    glEnableVertexArrayAttrib(vao, 1);
    glVertexArrayAttribFormat(vao, 1, 4, GL_FLOAT, GL_FALSE, offsetof(OverlayVertex, color));
    glVertexArrayAttribBinding(vao, 1, 0);
    m_lineVao = gl::GlHandle<gl::deleteVertexArray>(vao);
}

void OverlayPass::drawSelection(const GpuScene& gpu, std::uint64_t node, const glm::mat4& viewProj,
                                glm::vec4 color)
{
    if (!node)
        return;
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_DEPTH_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    m_highlight.use();
    m_highlight.set("uViewProj", viewProj);
    m_highlight.set("uColor", color);
    DrawFilter f;
    f.onlyNode = node;
    f.bindTextures = false;
    drawScene(gpu, m_highlight, f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_BLEND);
}

void OverlayPass::drawLines(const std::vector<OverlayVertex>& lines, const glm::mat4& viewProj)
{
    if (lines.empty())
        return;
    m_lineBuffer.upload(lines);
    glVertexArrayVertexBuffer(m_lineVao.id(), 0, m_lineBuffer.id(), 0, sizeof(OverlayVertex));
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    m_lines.use();
    m_lines.set("uViewProj", viewProj);
    glBindVertexArray(m_lineVao.id());
    glLineWidth(1.0f);
    glDrawArrays(GL_LINES, 0, GLsizei(lines.size()));
    glDisable(GL_BLEND);
}

} // namespace lucent
